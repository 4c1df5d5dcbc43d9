// 16-bit depth images (PNG, millimetres) to and from DepthFrame.
#pragma once

#include "hv/DepthFrame.h"

#include <string>

namespace hv {

class DepthImageFile {
 public:
  // Reads a single-channel 16-bit image; its size must match `intrinsics`. Throws hv::Error naming the
  // file and the problem (missing, unreadable, 8-bit or colour, wrong size).
  static DepthFrame read(const std::string& path, const CameraIntrinsics& intrinsics);
  // The camera preset whose image size matches the file, for files opened without a camera.
  static CameraIntrinsics guessIntrinsics(const std::string& path);
  // Writes depth rounded to whole millimetres as a 16-bit PNG, atomically (temporary file + rename).
  static void write(const std::string& path, const DepthFrame& frame);
};

}  // namespace hv
