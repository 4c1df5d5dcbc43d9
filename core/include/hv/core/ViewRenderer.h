// The official integer z-buffer rendering of virtual views from a raw crop (method.md §3), on the CPU.
#pragma once

#include "hv/core/ViewRenderParams.h"

#include <cstdint>

namespace hv {

class ViewRenderer {
 public:
  static constexpr int kSize = 176;

  // cropsMm: frames x 176 x 176 raw depth (mm, 0 = background); params: frames x views;
  // out: frames x views x 176 x 176 integer depth in mm along the virtual camera's z, 0 = nothing drawn.
  // Parallel over (frame, view); no allocation per pixel. Points that land behind a camera are not drawn.
  static void renderCpu(const float* cropsMm, int frames, const ViewRenderParams* params, int views, std::int32_t* out);

  // Whether this build has the CUDA kernels and a usable GPU is present.
  static bool cudaAvailable();
};

}  // namespace hv
