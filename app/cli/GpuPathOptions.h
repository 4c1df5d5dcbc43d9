// The switches of the batched GPU path, one description for every subcommand that runs it (analyze,
// bench): --precision, --graphs, --channels-last, --fused-conv, --in-flight.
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
  // Graphs, channels-last and fused convolutions as asked (they matter on CUDA only; Pipeline ignores
  // them elsewhere). --graphs auto turns graphs on for a steady-state measurement (bench) only: with fused
  // convolutions, `analyze` of 4 000 frames took 20.6 s with graphs and 17.5 s without on an H200
  // (docs/performance.md), their one-off capture and cuDNN search not won back.
  void applyTo(hv::Pipeline& pipeline, bool steadyState) const;
  // "precision", "cuda_graphs", "channels_last", "fused_convolutions" and "batches_in_flight" of a run's
  // JSON summary, as `pipeline` runs them.
  void describe(hv::JsonValue& out, const hv::Pipeline& pipeline) const;
  // "fp16, CUDA graphs off, channels-last on, fused convolutions on, 1 batch in flight", for stderr.
  std::string summary(const hv::Pipeline& pipeline) const;

 private:
  // fp16 with fused convolutions: the fastest measured, and it moved the trained model's fused joints by
  // 0.007 mm (UNIFORM-25) and 0.017 mm (teacher-3) from fp32 on average, within the 0.05 mm bound, where
  // bf16 moved them by 0.07 and 0.12 mm. Channels-last: faster at every batch size and precision measured.
  std::string precision_ = "fp16", graphs_ = "auto", channelsLast_ = "on", fusedConv_ = "on";
  int inFlight_ = 1;
};
