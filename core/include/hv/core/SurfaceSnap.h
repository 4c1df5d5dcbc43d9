// Where a joint dragged in a rendered view lies in depth: on the surface that view's z-buffer holds.
#pragma once

#include "hv/core/FrameAnalysis.h"

#include <Eigen/Core>
#include <optional>

namespace hv {

class SurfaceSnap {
 public:
  // The normalised depth (as A2J's uvd) of the measured pixel of rendered view `view` nearest to crop
  // pixel `uvCrop`, within `radiusPx`; nothing when that neighbourhood holds no surface.
  static std::optional<double> normalizedDepthNear(const FrameAnalysis& analysis, int view,
                                                   const Eigen::Vector2d& uvCrop, int radiusPx = 4);
};

}  // namespace hv
