// The one near-to-far colour ramp for depth, shared by the studio's point clouds and exported images.
#pragma once

#include <array>

namespace hv {

// t in [0, 1] (near to far; clamped) -> RGB: yellow, orange, magenta, blue, readable on dark grey.
std::array<unsigned char, 3> depthColour(float t);

}  // namespace hv
