// The centre refiner's torch module (internal to hv_core: CentreRefiner and its trainer).
#pragma once

#include "hv/core/CentreRefiner.h"

#include <torch/nn/module.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

namespace hv {

// Four strided 3x3/5x5 convolutions (64 -> 4 pixels) and two fully connected layers to the offset, in
// units of half the cube. Small on purpose: it runs up to three times per frame on the CPU.
struct CentreNetImpl : torch::nn::Module {
  CentreNetImpl();
  torch::Tensor forward(const torch::Tensor& input);  // (B, 1, 64, 64) -> (B, 3)

  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr}, conv4{nullptr};
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(CentreNet);

// Torch keeps a top-level module in a shared_ptr (its state dict walks the module tree from it).
struct CentreRefiner::Network {
  CentreNet net;
};

}  // namespace hv
