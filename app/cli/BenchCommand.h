// `handview bench`: frames per second of the pipeline, in the layout of the official table.
#pragma once

#include "GpuPathOptions.h"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

class BenchCommand {
 public:
  explicit BenchCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::string device_, model_, backbone_ = "resnet50";
  std::vector<std::string> columns_;  // empty: all of the official table's
  GpuPathOptions gpu_;
  int batch_ = 64, frames_ = 64;
  double seconds_ = 1.0;
  bool json_ = false;
};
