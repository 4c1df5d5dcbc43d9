// Internal to hv_core: the tensor twin of fusionWeights/fuseJoints (ViewSelection.h) on whole batches,
// for the batched GPU path and the trainer's joint loss (differentiable).
#pragma once

#include "hv/core/ViewSelection.h"

#include <torch/types.h>

namespace hv::batch {

// Per frame the weights of its N selected views (B, N): softmax over their logits (confidence) or 1/N
// each (mean: the logits are not read and may be undefined; the views' joints (B, N, J, 3) give the shape
// and the type).
torch::Tensor fusionWeights(Fusion fusion, const torch::Tensor& selectedLogits, const torch::Tensor& selectedXyz);
// The selected views' joints (B, N, J, 3) weighted by (B, N) and summed: (B, J, 3).
torch::Tensor fuseJoints(const torch::Tensor& xyz, const torch::Tensor& weights);
// Confidence fusion of the k views with the largest logits (B, V) among all views' joints (B, V, J, 3).
torch::Tensor fuseTopK(const torch::Tensor& logits, const torch::Tensor& xyz, int k);

}  // namespace hv::batch
