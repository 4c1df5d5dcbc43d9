// The switches of the batched GPU path, one description for every subcommand that runs it (analyze,
// bench): --precision, --graphs, --channels-last, --fused-conv, --in-flight.
#pragma once

#include "hv/core/Json.h"
#include "hv/core/PipelineOptions.h"

#include <CLI/CLI.hpp>
#include <string>

namespace hv {
class Pipeline;
}  // namespace hv

class GpuPathOptions {
 public:
  GpuPathOptions();  // the defaults: PipelineOptions::fastest, graphs auto
  void addTo(CLI::App& command);
  // The pipeline's options for `device` as asked (the switches matter on CUDA only; Pipeline ignores
  // them elsewhere). --graphs auto turns graphs on for a steady-state measurement (bench) only: in
  // `analyze`, their one-off capture and cuDNN search were not won back (docs/performance.md).
  hv::PipelineOptions pipelineOptions(hv::Device device, bool steadyState) const;
  // "precision", "cuda_graphs", "channels_last", "fused_convolutions" and "batches_in_flight" of a run's
  // JSON summary, as `pipeline` runs them.
  void describe(hv::Json& out, const hv::Pipeline& pipeline) const;
  // "fp16, CUDA graphs off, channels-last on, fused convolutions on, 1 batch in flight", for stderr.
  std::string summary(const hv::Pipeline& pipeline) const;

 private:
  std::string precision_, graphs_ = "auto", channelsLast_, fusedConv_;
  int inFlight_ = 1;
};
