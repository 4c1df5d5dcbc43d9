// `handview analyze` (a recording -> per-frame results, a summary, or the UNIFORM/SELECT/LIGHT table)
// and `handview merge` (shards -> one result file).
#pragma once

#include "GpuPathOptions.h"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

class AnalyzeCommand {
 public:
  explicit AnalyzeCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::string recording_, frames_, model_, device_, selector_ = "student", fusion_ = "confidence", locator_ = "default",
                                                    out_, format_, shard_, camera_, prefilter_ = "none";
  GpuPathOptions gpu_;
  int views_ = 3, batch_ = 32;
  std::uint64_t randomSeed_ = 0;
  bool json_ = false, table_ = false, quiet_ = false, full_ = false;
};

class MergeCommand {
 public:
  explicit MergeCommand(CLI::App& app);
  bool chosen() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::vector<std::string> shards_;
  std::string out_;
};

// The bundled model: $HANDVIEW_MODEL, else the installed one (hv::InstalledData).
std::string defaultModelDirectory();
