// Internal to hv_core: which tensors our CUDA kernels (core/cuda) take, and the element code they are
// passed with.
#pragma once

#include <ATen/core/Tensor.h>

namespace hv {

// A 4-D CUDA tensor of float32, float16 or bfloat16, contiguous in `format`. Always false in builds
// without CUDA LibTorch, whose tensors never live on a GPU.
bool isCudaKernelTensor(const at::Tensor& t, at::MemoryFormat format);

// The kernels' code for `type` (the types of core/cuda/ElementToFloat.cuh): 0 float32, 1 float16,
// 2 bfloat16. Only for the types isCudaKernelTensor accepts.
int cudaKernelElementType(at::ScalarType type);

}  // namespace hv
