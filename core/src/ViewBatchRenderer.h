// Tensor front end of the renderer: picks the CUDA kernels when the crops live on the GPU.
#pragma once

#include "hv/core/ViewGeometry.h"

#include <ATen/core/Tensor.h>
#include <vector>

namespace hv {

class ViewBatchRenderer {
 public:
  // cropsMm: (F, 176, 176) float32; params: (F, V, 19) float64 on the same device (see renderParams()).
  // Returns (F, V, 176, 176) int32 on that device. CUDA tensors use one scatter launch for all F x V views.
  static at::Tensor render(const at::Tensor& cropsMm, const at::Tensor& params);

  // Packs the parameters of `views` of each frame into the (F, V, 19) float64 CPU tensor render() takes.
  static at::Tensor renderParams(const std::vector<ViewGeometry>& frames, const std::vector<int>& views);
};

}  // namespace hv
