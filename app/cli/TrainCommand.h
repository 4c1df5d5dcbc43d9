// `handview train`: the two training stages from the command line.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

class TrainCommand {
 public:
  explicit TrainCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  int runCentre() const;
  CLI::App* command_;
  std::string stage_ = "teacher", data_ = "synth", out_, model_, device_, backbone_ = "resnet18", heldOut_, name_,
              camera_ = "nyu", scale_ = "1:1", clutter_;
  bool resume_ = false, fp32_ = false, quiet_ = false, json_ = false, keepBest_ = false;
  int steps_ = 1000, batch_ = 0, decayEvery_ = 500, select_ = 3, frames_ = 10000, evalEvery_ = 100, evalFrames_ = 256,
      checkpointEvery_ = 200;
  double maxTime_ = 0;
  double lr_ = 5e-4, gamma_ = 0.95, cube_ = 280, rotate_ = 0, depthNoise_ = 0, jitter_ = 0;
  std::uint64_t seed_ = 0;
};
