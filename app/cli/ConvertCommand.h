// `handview convert`: the official checkpoints (.pth) into a model bundle, through
// tools/convert_official_checkpoint.py (the same flags), then loaded back strictly before it is kept.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

class ConvertCommand {
 public:
  explicit ConvertCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::string teacher_, student_, dataset_, out_, name_, python_;
  bool half_ = false, force_ = false, json_ = false;
};
