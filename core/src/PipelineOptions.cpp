// Names and checks of the pipeline's options.
#include "hv/core/PipelineOptions.h"

#include "hv/core/Error.h"

namespace hv {

std::string precisionName(Precision p) {
  return p == Precision::BFloat16 ? "bf16" : p == Precision::Float16 ? "fp16" : "fp32";
}

Precision precisionFromName(const std::string& name) {
  if (name == "fp32") return Precision::Float32;
  if (name == "bf16") return Precision::BFloat16;
  if (name == "fp16") return Precision::Float16;
  throw Error("unknown precision '" + name + "' (known: fp32, bf16, fp16)");
}

PipelineOptions PipelineOptions::fastest(Device device) {
  PipelineOptions o;
  o.device = device;
  o.precision = Precision::Float16;
  o.channelsLast = true;
  o.fusedConvolutions = true;
  return o;
}

void PipelineOptions::validate() const {
  if (batchesInFlight < 1 || batchesInFlight > 8) {
    throw Error("batches in flight: 1 to 8, not " + std::to_string(batchesInFlight));
  }
}

}  // namespace hv
