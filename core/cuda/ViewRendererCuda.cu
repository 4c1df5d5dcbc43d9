// CUDA renderer: one scatter launch for every (frame, view) of a batch, same integer results as the CPU.
#include "../src/ViewRenderKernel.h"

#include <cuda_runtime.h>
#include <cstdint>

namespace hv {
namespace {

constexpr int kPixels = render::kSize * render::kSize;
constexpr int kThreads = 256;
constexpr int kParamDoubles = sizeof(ViewRenderParams) / sizeof(double);

// grid: x covers the crop's pixels, y = view, z = frame. The z-buffer holds unsigned depths, empty = ~0u.
__global__ void scatterViews(const float* __restrict__ crops, const ViewRenderParams* __restrict__ params, int views,
                             unsigned* __restrict__ zbuffers) {
  __shared__ ViewRenderParams p;
  const int view = blockIdx.y, frame = blockIdx.z;
  const long long job = static_cast<long long>(frame) * views + view;
  if (threadIdx.x < kParamDoubles) {
    reinterpret_cast<double*>(&p)[threadIdx.x] = reinterpret_cast<const double*>(params + job)[threadIdx.x];
  }
  __syncthreads();
  const int pixel = blockIdx.x * blockDim.x + threadIdx.x;
  if (pixel >= kPixels) return;
  const int d = static_cast<int>(rint(crops[static_cast<long long>(frame) * kPixels + pixel]));
  if (d == 0) return;
  int z;
  const int target = render::projectCropPixel(p, pixel % render::kSize, pixel / render::kSize, d, &z);
  if (target >= 0) atomicMin(zbuffers + job * kPixels + target, static_cast<unsigned>(z));
}

__global__ void emptyToBackground(unsigned* __restrict__ zbuffers, long long count) {
  const long long i = static_cast<long long>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < count && zbuffers[i] == ~0u) zbuffers[i] = 0;
}

}  // namespace

bool cudaRendererAvailable() {
  int devices = 0;
  return cudaGetDeviceCount(&devices) == cudaSuccess && devices > 0;
}

// All pointers are device pointers; `out` receives frames x views x 176 x 176 int32 depths (mm).
// Returns the CUDA error of the launches (cudaSuccess when queued fine).
cudaError_t renderViewsCuda(const float* crops, int frames, const ViewRenderParams* params, int views,
                            std::int32_t* out, cudaStream_t stream) {
  if (frames <= 0 || views <= 0) return cudaSuccess;
  const long long count = static_cast<long long>(frames) * views * kPixels;
  unsigned* zbuffers = reinterpret_cast<unsigned*>(out);
  cudaError_t status = cudaMemsetAsync(zbuffers, 0xFF, count * sizeof(unsigned), stream);
  if (status != cudaSuccess) return status;
  const dim3 grid((kPixels + kThreads - 1) / kThreads, views, frames);
  scatterViews<<<grid, kThreads, 0, stream>>>(crops, params, views, zbuffers);
  emptyToBackground<<<static_cast<unsigned>((count + kThreads - 1) / kThreads), kThreads, 0, stream>>>(zbuffers, count);
  return cudaGetLastError();
}

}  // namespace hv
