// Label text (the ICVL reader; Hands2019 shares its line parser): frames or an hv::Error.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/IcvlRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("test_seq_1.txt", data, size);
  try {
    const hv::IcvlRecording recording(path);
    (void)recording.frameCount();
  } catch (const hv::Error&) {
  }
  return 0;
}
