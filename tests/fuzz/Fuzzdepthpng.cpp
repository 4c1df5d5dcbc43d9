// Depth image decoding (OpenCV's PNG reader under DepthImageFile): a 16-bit frame of the camera's size,
// NYU's packed RGB, or an hv::Error naming the file.
#include "FuzzInput.h"
#include "hv/core/CameraIntrinsics.h"
#include "hv/core/Error.h"
#include "hv/io/DepthImageFile.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("depth.png", data, size);
  try {
    const hv::DepthFrame frame = hv::DepthImageFile::read(path);
    if (frame.depthMm.size() != static_cast<size_t>(frame.width()) * frame.height()) std::abort();
  } catch (const hv::Error&) {
  }
  try {
    const hv::DepthFrame frame =
        hv::DepthImageFile::readPackedRgb(path, hv::CameraIntrinsics::preset(hv::Dataset::Nyu));
    if (frame.depthMm.size() != static_cast<size_t>(frame.width()) * frame.height()) std::abort();
  } catch (const hv::Error&) {
  }
  return 0;
}
