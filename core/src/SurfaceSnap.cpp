// Snapping a dragged joint to the rendered surface.
#include "hv/core/SurfaceSnap.h"

#include <cmath>
#include <cstdint>

namespace hv {

std::optional<double> SurfaceSnap::normalizedDepthNear(const FrameAnalysis& analysis, int view,
                                                       const Eigen::Vector2d& uvCrop, int radiusPx) {
  const int size = HandCrop::kSize;
  const size_t viewPixels = static_cast<size_t>(size) * size;
  if (view < 0 || analysis.renderedViewsMm.size() < (static_cast<size_t>(view) + 1) * viewPixels) return std::nullopt;
  const std::int32_t* depth = analysis.renderedViewsMm.data() + static_cast<size_t>(view) * viewPixels;
  const int u0 = static_cast<int>(std::lround(uvCrop.x())), v0 = static_cast<int>(std::lround(uvCrop.y()));
  std::optional<double> nearest;
  int best = (radiusPx + 1) * (radiusPx + 1) * 2;
  for (int dv = -radiusPx; dv <= radiusPx; ++dv) {
    for (int du = -radiusPx; du <= radiusPx; ++du) {
      const int u = u0 + du, v = v0 + dv;
      if (u < 0 || v < 0 || u >= size || v >= size || depth[v * size + u] <= 0 || du * du + dv * dv >= best) continue;
      best = du * du + dv * dv;
      nearest = analysis.crop.normalizedDepth(static_cast<float>(depth[v * size + u]));
    }
  }
  return nearest;
}

}  // namespace hv
