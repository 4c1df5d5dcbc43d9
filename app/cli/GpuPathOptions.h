// The switches of the batched GPU path, one description for every subcommand that runs it (analyze,
// bench): --precision, --graphs, --channels-last, --fused-conv.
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
  // Graphs and channels-last as asked (both matter on CUDA only; Pipeline ignores them elsewhere). With
  // --graphs auto, graphs are on for a run of at least kGraphsPayFrom frames.
  void applyTo(hv::Pipeline& pipeline, long frames) const;
  // Measured on an H200 (docs/performance.md): graph batches were 31 % faster, after a one-off 2.5 s of
  // cuDNN's algorithm search and capture, so they pay from about this many frames.
  static constexpr long kGraphsPayFrom = 5000;
  // "precision", "cuda_graphs", "channels_last" and "fused_convolutions" of a run's JSON summary, as
  // `pipeline` runs them.
  void describe(hv::JsonValue& out, const hv::Pipeline& pipeline) const;
  // "fp32, CUDA graphs off, channels-last off", for a line on stderr.
  std::string summary(const hv::Pipeline& pipeline) const;

 private:
  // fp32: bf16 moved teacher-3's fused joints by 0.07 mm on average (the bound is 0.05). Channels-last:
  // faster at every batch size and precision measured.
  std::string precision_ = "fp32", graphs_ = "auto", channelsLast_ = "on", fusedConv_ = "off";
};
