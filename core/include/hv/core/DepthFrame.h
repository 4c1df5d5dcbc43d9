// One depth image in millimetres with its camera and, when known, its ground-truth joints.
#pragma once

#include "hv/core/CameraIntrinsics.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace hv {

struct DepthFrame {
  std::string name;  // shown in messages: file name or "frame 12 of X"
  CameraIntrinsics intrinsics;
  std::vector<float> depthMm;                        // row-major width*height, 0 = no measurement
  std::optional<Eigen::MatrixX3d> groundTruthXyzMm;  // joints x 3, camera frame (y down)
  std::string layoutName;                            // JointLayout of groundTruthXyzMm, empty when there is none

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  float at(int u, int v) const { return depthMm[static_cast<size_t>(v) * intrinsics.width + u]; }
  // Throws hv::Error naming the frame when the buffer size does not match the intrinsics
  // or a depth value is NaN, infinite or negative.
  void validate() const;
};

}  // namespace hv
