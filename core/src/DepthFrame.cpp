// Validation of depth frames at the boundary between files and the method.
#include "hv/core/DepthFrame.h"

#include "hv/core/Error.h"

#include <cmath>

namespace hv {

void DepthFrame::validate() const {
  const std::string who = name.empty() ? std::string("depth frame") : name;
  if (intrinsics.width <= 0 || intrinsics.height <= 0) throw Error(who + ": image size is not set");
  const size_t expected = static_cast<size_t>(intrinsics.width) * intrinsics.height;
  if (depthMm.size() != expected) {
    throw Error(who + ": holds " + std::to_string(depthMm.size()) + " depth values, expected " +
                std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
  for (size_t i = 0; i < depthMm.size(); ++i) {
    const float d = depthMm[i];
    if (!std::isfinite(d) || d < 0) {
      throw Error(who + ": invalid depth " + std::to_string(d) + " at pixel (" + std::to_string(i % intrinsics.width) +
                  ", " + std::to_string(i / intrinsics.width) + ")");
    }
  }
  if (groundTruthXyzMm && !groundTruthXyzMm->allFinite()) throw Error(who + ": ground-truth joints contain NaN or inf");
}

}  // namespace hv
