// Internal to hv_core: the ResNet stem's max pool (3x3, stride 2, padding 1) for the folded networks.
#pragma once

#include <ATen/core/Tensor.h>

namespace hv::nn {

// As torch's max_pool2d(x, 3, 2, 1), NaNs included. Channels-last CUDA tensors of fp32, fp16 or bf16 whose
// channels fill 16-byte loads go to our own kernel (core/cuda/MaxPoolCuda.cu); everything else to LibTorch's.
at::Tensor stemMaxPool(const at::Tensor& x);
bool stemMaxPoolHasKernelFor(const at::Tensor& x);  // whether x goes to our kernel (false in CPU builds)

}  // namespace hv::nn
