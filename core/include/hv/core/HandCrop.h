// The 3D-cube crop of the hand to 176x176 exactly as the official implementation computes it (method.md §1.2, §1.4).
#pragma once

#include "hv/core/DepthFrame.h"

#include <Eigen/Core>
#include <vector>

namespace hv {

struct HandCrop {
  static constexpr int kSize = 176;

  Eigen::Vector3d centreUvd;    // com_2d: pixel u, v and depth (mm)
  Eigen::Vector3d centreXyzMm;  // com_3d: back-projection of centreUvd
  Eigen::Vector3d cubeMm;       // cube edge along x, y, z
  // crop_trans, float32 as in the official code: original pixel (u, v, 1) -> crop pixel, corner aligned.
  Eigen::Matrix3f cropTrans;
  std::vector<float> depthMm;  // kSize*kSize raw depth in mm, 0 = background
  int validPixels = 0;

  // Crops `frame` around `centreUvd`. Throws hv::Error ("no valid hand ...") when fewer than 40 pixels,
  // or fewer than 1 % of the crop, remain inside the cube.
  static HandCrop fromFrame(const DepthFrame& frame, const Eigen::Vector3d& centreUvd, const Eigen::Vector3d& cubeMm);

  // Depth normalisation of §1.4 (background -> +1, hand in about [-1, 1], not clipped), for any crop-sized map.
  std::vector<float> normalized(const std::vector<float>& mapMm) const;
  std::vector<float> normalized() const { return normalized(depthMm); }
  float normalizedDepth(float depthMm) const;
  float depthFromNormalized(float normalized) const;

  Eigen::Vector2d originalToCrop(const Eigen::Vector2d& uv) const;
  Eigen::Vector2d cropToOriginal(const Eigen::Vector2d& uvCrop) const;
};

}  // namespace hv
