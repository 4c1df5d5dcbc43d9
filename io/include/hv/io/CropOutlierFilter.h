// Removing flying pixels (the mixed depths along silhouettes) from a hand crop before its views are
// rendered: turned by up to 60 degrees they become streaks. PCL's statistical or radius outlier
// removal on the crop's back-projected points; removed pixels become background.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/HandCrop.h"

#include <string>

namespace hv {

struct CropOutlierFilterOptions {
  enum class Method { None, Statistical, Radius };
  Method method = Method::None;
  int meanNeighbours = 16;    // statistical: k nearest neighbours ...
  double stddevFactor = 2.0;  // ... points farther than mean + factor * stddev of the mean distances go
  double radiusMm = 6;        // radius: fewer than minNeighbours within radiusMm go
  int minNeighbours = 5;
  static Method methodFromName(const std::string& name);  // "none", "statistical", "radius"
};

class CropOutlierFilter {
 public:
  // Filters `crop` in place; returns the number of pixels removed.
  static int apply(HandCrop& crop, const CameraIntrinsics& intrinsics, const CropOutlierFilterOptions& options);
};

}  // namespace hv
