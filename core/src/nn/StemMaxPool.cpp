#include "nn/StemMaxPool.h"

#include "CudaKernelTensor.h"
#include "hv/core/Error.h"

#include <ATen/ATen.h>

#include <cstdint>
#include <string>

#ifdef HV_HAVE_CUDA
#include <cuda_runtime.h>
#ifdef HV_TORCH_CUDA
#include <c10/cuda/CUDAStream.h>
#endif
namespace hv {
cudaError_t maxPool3x3Stride2Cuda(const void* in, void* out, int elementType, int batch, int height, int width,
                                  int channels, int outHeight, int outWidth, cudaStream_t stream);
}
#endif

namespace hv::nn {

bool stemMaxPoolHasKernelFor(const at::Tensor& x) {
  return isCudaKernelTensor(x, at::MemoryFormat::ChannelsLast) && (x.size(1) * x.element_size()) % 16 == 0 &&
         reinterpret_cast<std::uintptr_t>(x.data_ptr()) % 16 == 0 && x.size(2) > 0 && x.size(3) > 0;
}

at::Tensor stemMaxPool(const at::Tensor& x) {
#if defined(HV_HAVE_CUDA) && defined(HV_TORCH_CUDA)
  if (stemMaxPoolHasKernelFor(x)) {
    const std::int64_t outHeight = (x.size(2) - 1) / 2 + 1, outWidth = (x.size(3) - 1) / 2 + 1;
    at::Tensor out = at::empty({x.size(0), x.size(1), outHeight, outWidth},
                               x.options().memory_format(at::MemoryFormat::ChannelsLast));
    // LibTorch's current stream, so that the launch orders with its kernels and joins a graph capture.
    const cudaError_t status =
        maxPool3x3Stride2Cuda(x.data_ptr(), out.data_ptr(), cudaKernelElementType(x.scalar_type()),
                              static_cast<int>(x.size(0)), static_cast<int>(x.size(2)), static_cast<int>(x.size(3)),
                              static_cast<int>(x.size(1)), static_cast<int>(outHeight), static_cast<int>(outWidth),
                              c10::cuda::getCurrentCUDAStream(x.device().index()).stream());
    if (status != cudaSuccess) throw Error(std::string("max pool: CUDA launch failed: ") + cudaGetErrorString(status));
    return out;
  }
#endif
  return at::max_pool2d(x, {3, 3}, {2, 2}, {1, 1});
}

}  // namespace hv::nn
