// `handview compare A B`: two runs' results over one recording (JSON or .h5), the frames and joints where
// their fused poses differ most, and the mean difference, as a table, JSON or CSV.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

class CompareCommand {
 public:
  explicit CompareCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::string a_, b_, csv_;
  int top_ = 10;
  bool json_ = false;
};
