// A HandView recording's recording.json, strictly validated: either a recording or an hv::Error.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/HandViewRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  hv::fuzz::writeInput(hv::HandViewRecording::kManifest, data, size);
  try {
    const hv::HandViewRecording recording(hv::fuzz::folder());
    (void)recording.frameCount();
  } catch (const hv::Error&) {
  }
  return 0;
}
