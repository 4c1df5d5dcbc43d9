// The ResNet stem's 3x3, stride-2, padding-1 max pool over channels-last tensors. LibTorch's NHWC max pool
// spends 67 us on the stem output of 25 fp16 views (Nsight Compute, H200), a twentieth of the views'
// convolutions; reading 25 MB and writing 6 MB takes this kernel a fraction of that.
#include "ElementToFloat.cuh"

#include <cuda_bf16.h>
#include <cuda_fp16.h>
#include <cuda_runtime.h>

#include <cstdint>

namespace hv {
namespace {

constexpr int kThreads = 256;
constexpr int kBytesPerThread = 16;  // one 128-bit load of adjacent channels per tap

// One thread: kLanes adjacent channels of one output pixel. A NaN wins, as in LibTorch's max pool.
template <typename T>
__global__ void maxPool3x3Stride2(const T* __restrict__ in, T* __restrict__ out, int height, int width, int channels,
                                  int outHeight, int outWidth, long long jobs) {
  constexpr int kLanes = kBytesPerThread / sizeof(T);
  const long long job = static_cast<long long>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (job >= jobs) return;
  const int groups = channels / kLanes;
  const int group = static_cast<int>(job % groups);
  long long pixel = job / groups;
  const int ox = static_cast<int>(pixel % outWidth);
  pixel /= outWidth;
  const int oy = static_cast<int>(pixel % outHeight);
  const long long n = pixel / outHeight;

  float best[kLanes];
  bool any = false;
  for (int dy = 0; dy < 3; ++dy) {
    const int y = 2 * oy - 1 + dy;
    if (y < 0 || y >= height) continue;
    for (int dx = 0; dx < 3; ++dx) {
      const int x = 2 * ox - 1 + dx;
      if (x < 0 || x >= width) continue;
      const long long offset = ((n * height + y) * width + x) * channels + static_cast<long long>(group) * kLanes;
      uint4 raw = *reinterpret_cast<const uint4*>(in + offset);
      const T* v = reinterpret_cast<const T*>(&raw);
      for (int k = 0; k < kLanes; ++k) {
        const float f = toFloat(v[k]);
        if (!any || f > best[k] || isnan(f)) best[k] = f;
      }
      any = true;
    }
  }
  // Every window holds at least its centre tap, so `best` is always set; the conversion back is exact.
  uint4 raw;
  T* v = reinterpret_cast<T*>(&raw);
  for (int k = 0; k < kLanes; ++k) v[k] = static_cast<T>(best[k]);
  *reinterpret_cast<uint4*>(out + ((n * outHeight + oy) * outWidth + ox) * channels +
                            static_cast<long long>(group) * kLanes) = raw;
}

template <typename T>
cudaError_t launch(const void* in, void* out, int batch, int height, int width, int channels, int outHeight,
                   int outWidth, cudaStream_t stream) {
  const long long jobs =
      static_cast<long long>(batch) * outHeight * outWidth * (channels / (kBytesPerThread / sizeof(T)));
  if (jobs == 0) return cudaSuccess;
  maxPool3x3Stride2<T><<<static_cast<unsigned>((jobs + kThreads - 1) / kThreads), kThreads, 0, stream>>>(
      static_cast<const T*>(in), static_cast<T*>(out), height, width, channels, outHeight, outWidth, jobs);
  return cudaGetLastError();
}

}  // namespace

// NHWC in and out, 16-byte aligned, channels x element size a multiple of 16 bytes. elementType: 0 float32,
// 1 float16, 2 bfloat16.
cudaError_t maxPool3x3Stride2Cuda(const void* in, void* out, int elementType, int batch, int height, int width,
                                  int channels, int outHeight, int outWidth, cudaStream_t stream) {
  switch (elementType) {
    case 0:
      return launch<float>(in, out, batch, height, width, channels, outHeight, outWidth, stream);
    case 1:
      return launch<__half>(in, out, batch, height, width, channels, outHeight, outWidth, stream);
    case 2:
      return launch<__nv_bfloat16>(in, out, batch, height, width, channels, outHeight, outWidth, stream);
    default:
      return cudaErrorInvalidValue;
  }
}

}  // namespace hv
