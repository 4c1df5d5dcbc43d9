// Azure Kinect .mkv recordings, read through libavformat and HandView's walk over the Matroska element
// headers: opening (tracks, tags, calibration.json, the index of depth blocks) and its first, middle and
// last frames, or an hv::Error naming the file.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/AzureKinectRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("input.mkv", data, size);
  try {
    const hv::AzureKinectRecording recording(path);
    const int n = recording.frameCount();
    for (int i : {0, n / 2, n - 1}) {
      (void)recording.frame(i);
      (void)recording.timestampUs(i);
    }
  } catch (const hv::Error&) {
  }
  return 0;
}
