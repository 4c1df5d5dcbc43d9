// The one rule every reader applies to ground truth as it takes it in, so that a damaged label is blamed on
// its own file and frame rather than surfacing later as a bad crop of a depth image.
#pragma once

#include "hv/core/Error.h"

#include <Eigen/Core>
#include <cmath>
#include <string>

namespace hv::io {

// Beyond this a value is damage, not a hand: depth sensors see a few metres.
constexpr double kMaxGroundTruthMm = 100000.0;

// `where` names the file and the frame ("labels.txt: line 7", "joint_data.mat: frame 3"). Every joint must be
// finite, within kMaxGroundTruthMm of the camera and in front of it (z > 0).
inline void checkGroundTruth(const Eigen::MatrixX3d& xyzMm, const std::string& where) {
  for (Eigen::Index j = 0; j < xyzMm.rows(); ++j) {
    const std::string joint = where + ": joint " + std::to_string(j);
    for (Eigen::Index c = 0; c < 3; ++c) {
      const double v = xyzMm(j, c);
      if (!std::isfinite(v)) throw Error(joint + " is not finite (" + std::to_string(v) + ")");
      if (std::abs(v) > kMaxGroundTruthMm) {
        throw Error(joint + " lies " + std::to_string(v) + " mm from the camera (more than " +
                    std::to_string(static_cast<int>(kMaxGroundTruthMm)) + " mm: damaged?)");
      }
    }
    if (!(xyzMm(j, 2) > 0)) {
      throw Error(joint + " has depth " + std::to_string(xyzMm(j, 2)) +
                  " mm (ground truth must lie in front of the camera)");
    }
  }
}

}  // namespace hv::io
