// Tensor dispatch of the renderer between the CPU loop and the CUDA kernels.
#include "ViewBatchRenderer.h"

#include "hv/core/Error.h"
#include "hv/core/ViewRenderer.h"

#include <ATen/ATen.h>

#ifdef HV_HAVE_CUDA
#include <cuda_runtime.h>
#ifdef HV_TORCH_CUDA
#include <c10/cuda/CUDAStream.h>
#endif
namespace hv {
cudaError_t renderViewsCuda(const float* crops, int frames, const ViewRenderParams* params, int views,
                            std::int32_t* out, cudaStream_t stream);
}
#endif

namespace hv {

at::Tensor ViewBatchRenderer::render(const at::Tensor& cropsMm, const at::Tensor& params) {
  constexpr int kSize = ViewRenderer::kSize;
  constexpr int kParams = sizeof(ViewRenderParams) / sizeof(double);
  if (cropsMm.dim() != 3 || cropsMm.size(1) != kSize || cropsMm.size(2) != kSize ||
      cropsMm.scalar_type() != at::kFloat) {
    throw Error("renderer: crops must be a (frames, 176, 176) float32 tensor");
  }
  if (params.dim() != 3 || params.size(0) != cropsMm.size(0) || params.size(2) != kParams ||
      params.scalar_type() != at::kDouble) {
    throw Error("renderer: parameters must be a (frames, views, 19) float64 tensor matching the crops");
  }
  if (params.device() != cropsMm.device()) throw Error("renderer: crops and parameters live on different devices");
  const at::Tensor crops = cropsMm.contiguous(), packed = params.contiguous();
  const int frames = static_cast<int>(crops.size(0)), views = static_cast<int>(packed.size(1));
  at::Tensor out = at::empty({frames, views, kSize, kSize}, crops.options().dtype(at::kInt));
  const auto* p = reinterpret_cast<const ViewRenderParams*>(packed.data_ptr<double>());
  if (crops.is_cuda()) {
#ifdef HV_HAVE_CUDA
#ifdef HV_TORCH_CUDA
    // LibTorch's current stream, so that the launches order with its kernels and join a CUDA graph capture.
    const cudaStream_t stream = c10::cuda::getCurrentCUDAStream(crops.device().index()).stream();
#else
    const cudaStream_t stream = nullptr;  // the legacy default stream, LibTorch's unless a caller changed it
#endif
    const cudaError_t status = renderViewsCuda(crops.data_ptr<float>(), frames, p, views, out.data_ptr<int>(), stream);
    if (status != cudaSuccess) throw Error(std::string("renderer: CUDA launch failed: ") + cudaGetErrorString(status));
#else
    throw Error("renderer: this build of HandView has no CUDA kernels");
#endif
  } else {
    ViewRenderer::renderCpu(crops.data_ptr<float>(), frames, p, views, out.data_ptr<int>());
  }
  return out;
}

at::Tensor ViewBatchRenderer::renderParams(const std::vector<ViewGeometry>& frames, const std::vector<int>& views) {
  constexpr int kParams = sizeof(ViewRenderParams) / sizeof(double);
  at::Tensor out = at::empty({static_cast<long>(frames.size()), static_cast<long>(views.size()), kParams}, at::kDouble);
  auto* p = reinterpret_cast<ViewRenderParams*>(out.data_ptr<double>());
  for (const ViewGeometry& frame : frames) {
    for (int view : views) *p++ = frame.renderParams(view);
  }
  return out;
}

}  // namespace hv
