// Internal to core/cuda: the tensor element types our kernels take (fp32, fp16, bf16), read as float.
#pragma once

#include <cuda_bf16.h>
#include <cuda_fp16.h>

namespace hv {

template <typename T>
__device__ __forceinline__ float toFloat(T v) {
  return static_cast<float>(v);
}
template <>
__device__ __forceinline__ float toFloat(__half v) {
  return __half2float(v);
}
template <>
__device__ __forceinline__ float toFloat(__nv_bfloat16 v) {
  return __bfloat162float(v);
}

}  // namespace hv
