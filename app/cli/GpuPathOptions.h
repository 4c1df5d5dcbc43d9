// The switches of the batched GPU path, one description for every subcommand that runs it (analyze,
// bench): --precision, --graphs, --channels-last.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace hv {
class JsonValue;
class Pipeline;
enum class Precision;
}  // namespace hv

class GpuPathOptions {
 public:
  void addTo(CLI::App& command);
  hv::Precision precision() const;
  // Graphs and channels-last as asked (both matter on CUDA only; Pipeline ignores them elsewhere).
  void applyTo(hv::Pipeline& pipeline) const;
  // "precision", "cuda_graphs" and "channels_last" of a run's JSON summary, as `pipeline` runs them.
  void describe(hv::JsonValue& out, const hv::Pipeline& pipeline) const;
  // "fp32, CUDA graphs off, channels-last off", for a line on stderr.
  std::string summary(const hv::Pipeline& pipeline) const;

 private:
  // Graphs and channels-last on: faster at every batch size and precision measured (docs/performance.md).
  std::string precision_ = "fp32", graphs_ = "on", channelsLast_ = "on";
};
