// The depth colour ramp: piecewise linear through four perceptually ordered stops.
#include "hv/core/DepthColourMap.h"

#include <algorithm>
#include <cmath>

namespace hv {

std::array<unsigned char, 3> depthColour(float t) {
  static const float stops[4][3] = {{253, 231, 37}, {245, 120, 40}, {190, 40, 130}, {60, 60, 200}};
  t = std::clamp(t, 0.0f, 1.0f) * 3;
  const int i = std::min(2, static_cast<int>(t));
  const float f = t - i;
  std::array<unsigned char, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<unsigned char>(std::lround(stops[i][k] * (1 - f) + stops[i + 1][k] * f));
  return c;
}

}  // namespace hv
