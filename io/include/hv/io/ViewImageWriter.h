// Rendered virtual views (and crops) as images: 16-bit PNG in mm, colour-mapped PNG, and a 5x5 contact sheet.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hv {

class ViewImageWriter {
 public:
  // One 176x176 depth map (mm, 0 = nothing) as a 16-bit PNG.
  static void writeDepth16(const std::string& path, const std::int32_t* depthMm, int width, int height);
  // The same map colour-mapped from near (warm) to far (cool) over [nearMm, farMm]; empty pixels dark grey.
  static void writeColour(const std::string& path, const std::int32_t* depthMm, int width, int height, float nearMm,
                          float farMm);
  // Views laid out in a grid of `columns` (the rig's 5x5 order), each colour-mapped, with its index.
  static void writeContactSheet(const std::string& path, const std::vector<std::int32_t>& viewsMm, int views, int size,
                                int columns, float nearMm, float farMm);
};

}  // namespace hv
