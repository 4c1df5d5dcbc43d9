// RealSense .bag recordings, read through librosbag_storage: opening (the bag's index, the camera info, the
// depth units, the first image's encoding) and its first, middle and last frames, or an hv::Error naming
// the file.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/RealSenseBagRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("input.bag", data, size);
  try {
    const hv::RealSenseBagRecording recording(path);
    const int n = recording.frameCount();
    for (int i : {0, n / 2, n - 1}) {
      (void)recording.frame(i);
      (void)recording.timestampUs(i);
    }
  } catch (const hv::Error&) {
  }
  return 0;
}
