// CPU renderer: one z-buffer per (frame, view), filled from the frame's list of valid crop pixels.
#include "hv/core/ViewRenderer.h"

#include "ViewRenderKernel.h"

#include <climits>
#include <cmath>
#include <vector>

namespace hv {

#ifdef HV_HAVE_CUDA
bool cudaRendererAvailable();  // ViewRendererCuda.cu
#endif

void ViewRenderer::renderCpu(const float* cropsMm, int frames, const ViewRenderParams* params, int views,
                             std::int32_t* out) {
  constexpr int kPixels = kSize * kSize;
  // The valid source pixels of each frame, gathered once and shared by all its views.
  std::vector<std::vector<int>> sources(frames);
  for (int f = 0; f < frames; ++f) {
    const float* crop = cropsMm + static_cast<size_t>(f) * kPixels;
    for (int i = 0; i < kPixels; ++i) {
      if (std::nearbyint(crop[i]) != 0) sources[f].push_back(i);
    }
  }
  const long long jobs = static_cast<long long>(frames) * views;
#pragma omp parallel for schedule(dynamic, 1)
  for (long long job = 0; job < jobs; ++job) {
    const int f = static_cast<int>(job / views);
    const ViewRenderParams& p = params[job];
    const float* crop = cropsMm + static_cast<size_t>(f) * kPixels;
    std::int32_t* zbuffer = out + static_cast<size_t>(job) * kPixels;
    for (int i = 0; i < kPixels; ++i) zbuffer[i] = INT_MAX;
    for (int i : sources[f]) {
      int z;
      const int target =
          render::projectCropPixel(p, i % kSize, i / kSize, static_cast<int>(std::nearbyint(crop[i])), &z);
      if (target >= 0 && z < zbuffer[target]) zbuffer[target] = z;
    }
    for (int i = 0; i < kPixels; ++i) {
      if (zbuffer[i] == INT_MAX) zbuffer[i] = 0;
    }
  }
}

bool ViewRenderer::cudaAvailable() {
#ifdef HV_HAVE_CUDA
  return cudaRendererAvailable();
#else
  return false;
#endif
}

}  // namespace hv
