// `handview annotations`: what a recording's annotation sidecar holds, and its corrections as ground truth.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

class AnnotationsCommand {
 public:
  explicit AnnotationsCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::string recording_, sidecar_, uvd_, recordingOut_, tag_;
  bool json_ = false;
};
