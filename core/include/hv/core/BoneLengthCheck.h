// Plausibility of corrected joints: the bones whose length is far from a reference hand's, so that an
// annotator sees a joint dragged onto the wrong finger or to the wrong depth.
#pragma once

#include "hv/core/JointLayout.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace hv {

struct BoneLengthDeviation {
  int bone = 0;  // index into JointLayout::bones
  double lengthMm = 0, referenceMm = 0;
};

class BoneLengthCheck {
 public:
  enum class Reference { None, GroundTruth, TypicalHand };

  // The reference lengths: the frame's own ground truth when it is in `layout`, else a typical adult hand
  // for our own 21-joint layout, else none (deviations() is then always empty).
  BoneLengthCheck(const JointLayout& layout, const std::optional<Eigen::MatrixX3d>& groundTruthXyzMm);
  Reference reference() const { return reference_; }
  // Bones of `jointsXyzMm` longer or shorter than the reference by more than `tolerance` (a fraction).
  std::vector<BoneLengthDeviation> deviations(const Eigen::MatrixX3d& jointsXyzMm, double tolerance = 0.25) const;

 private:
  const JointLayout& layout_;
  Reference reference_ = Reference::None;
  std::vector<double> referenceMm_;
};

}  // namespace hv
