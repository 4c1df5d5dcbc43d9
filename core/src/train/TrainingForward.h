// Internal to hv_core: the trainer's forward pass, differentiable: all 25 views rendered, A2J on them,
// the teacher over them; and the student on the crops.
#pragma once

#include "nn/ModelNetworks.h"
#include "train/TrainingBatch.h"

namespace hv {

struct TrainingForward {
  nn::A2JOutput heads;   // (B*V, ...)
  torch::Tensor logits;  // (B, V) teacher logits
  torch::Tensor joints;  // (B, V, J, 3) crop u, v, normalised depth
  torch::Tensor xyz;     // (B, V, J, 3) original camera (mm)
};

// `autocast`: the networks in bf16 autocast (CUDA with mixed precision), their outputs back in fp32.
TrainingForward forwardViews(nn::ModelNetworks& nets, const TrainingBatch& batch, bool autocast);
torch::Tensor studentLogits(nn::ModelNetworks& nets, const torch::Tensor& crops, bool autocast);

}  // namespace hv
