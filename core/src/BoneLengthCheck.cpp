// Bone lengths of corrected joints against a reference hand.
#include "hv/core/BoneLengthCheck.h"

#include "hv/core/SyntheticHand.h"

#include <cmath>

namespace hv {

BoneLengthCheck::BoneLengthCheck(const JointLayout& layout, const std::optional<Eigen::MatrixX3d>& truth)
    : layout_(layout) {
  if (truth && truth->rows() == layout.jointCount()) {
    for (const auto& [a, b] : layout.bones) referenceMm_.push_back((truth->row(a) - truth->row(b)).norm());
    reference_ = Reference::GroundTruth;
  } else if (layout.name == JointLayout::handView21().name) {
    const SyntheticHand typical;
    for (size_t b = 0; b < layout.bones.size(); ++b) referenceMm_.push_back(typical.boneLengthMm(static_cast<int>(b)));
    reference_ = Reference::TypicalHand;
  }
}

std::vector<BoneLengthDeviation> BoneLengthCheck::deviations(const Eigen::MatrixX3d& joints, double tolerance) const {
  std::vector<BoneLengthDeviation> out;
  if (reference_ == Reference::None || joints.rows() != layout_.jointCount()) return out;
  for (size_t b = 0; b < layout_.bones.size(); ++b) {
    const auto [i, j] = layout_.bones[b];
    const double length = (joints.row(i) - joints.row(j)).norm();
    // Bones of (nearly) zero reference length (coincident joints of a layout) say nothing.
    if (referenceMm_[b] > 1 && std::abs(length - referenceMm_[b]) > tolerance * referenceMm_[b]) {
      out.push_back({static_cast<int>(b), length, referenceMm_[b]});
    }
  }
  return out;
}

}  // namespace hv
