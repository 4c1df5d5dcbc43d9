// Internal to hv_core: the per-view joint mappings of method.md §1.5 on whole batches of tensors (frames x
// views), differentiable, shared by the trainer and the batched pipeline (their fusion: TensorFusion.h).
#pragma once

#include <torch/types.h>

namespace hv::batch {

// Each (frame, view)'s ViewRenderParams as floats (B, V, 19), plus per frame the crop centre depth and
// half the cube's z edge (B).
struct ViewBatchGeometry {
  torch::Tensor params, zc, half;
};

// Crop u, v and normalised depth (B, V, J, 3) -> original camera xyz (mm).
torch::Tensor cropToOriginal(const torch::Tensor& joints, const ViewBatchGeometry& g);
// Original camera joints (B, J, 3) -> every view's crop u, v and normalised depth (B, V, J, 3).
torch::Tensor originalToCrop(const torch::Tensor& xyz, const ViewBatchGeometry& g);
// Mean joint error per frame (B) of (B, J, 3) against (B, J, 3).
torch::Tensor meanJointError(const torch::Tensor& xyz, const torch::Tensor& truth);
// A2J's input (B*V, 3, H, W) from rendered depth (B, V, H, W): background -> +1, then (d - zc) / half.
torch::Tensor normalisedViews(const torch::Tensor& viewsMm, const ViewBatchGeometry& g);

}  // namespace hv::batch
