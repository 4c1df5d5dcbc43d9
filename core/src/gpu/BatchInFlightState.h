// Internal to hv_core: what a BatchInFlight holds between Pipeline::startBatch and finishBatch.
#pragma once

#include "gpu/CudaGraphCache.h"
#include "hv/core/BatchInFlight.h"
#include "hv/core/ViewSelection.h"

#include <optional>
#include <vector>

namespace hv {

struct BatchInFlight::State {
  std::vector<Estimate> estimates;  // done already (the CPU, random selection)
  std::optional<CudaGraphCache::Pending> pending;
  std::vector<at::Tensor> inputs;  // on the host, for an fp32 rerun
  SelectionOptions options;
  c10::ScalarType dtype = c10::kFloat;
  int lane = 0;
};

}  // namespace hv
