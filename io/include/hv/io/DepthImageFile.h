// 16-bit depth images (PNG, millimetres) to and from DepthFrame.
#pragma once

#include "hv/core/DepthFrame.h"

#include <cstdint>
#include <optional>
#include <string>

namespace hv {

class DepthImageFile {
 public:
  // The largest width or height read (docs/formats.md, Limits): checked in the PNG header before decoding.
  static constexpr std::uint32_t kMaxSide = 16384;
  // Reads a single-channel 16-bit PNG; its size must match `intrinsics`, and without them the camera
  // preset of that image size is used (cameraForSize). Type and size are checked in the header before
  // anything is decoded. Throws hv::Error naming the file and the problem (missing, not a PNG, truncated,
  // larger than kMaxSide, 8-bit or colour, wrong size).
  static DepthFrame read(const std::string& path, const std::optional<CameraIntrinsics>& intrinsics = std::nullopt);
  // NYU for 640x480, ICVL for 320x240, else the generic camera centred on the image.
  static CameraIntrinsics cameraForSize(int width, int height);
  // NYU's packing: an 8-bit RGB PNG with depth (mm) = (G << 8) | B; R is ignored. Checked as read() is.
  static DepthFrame readPackedRgb(const std::string& path, const CameraIntrinsics& intrinsics);
  // Writes depth rounded to whole millimetres as a 16-bit PNG, atomically (temporary file + rename).
  static void write(const std::string& path, const DepthFrame& frame);
};

}  // namespace hv
