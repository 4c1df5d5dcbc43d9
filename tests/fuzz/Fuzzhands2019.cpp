// A Hands2019 / BigHand training_joint_annotation.txt: frames of 21 finite joints, or an hv::Error
// naming the file and the line.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/Hands2019Recording.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("training_joint_annotation.txt", data, size);
  try {
    const hv::Hands2019Recording recording(path);
    if (recording.frameCount() < 1) std::abort();  // an empty annotation must be refused
  } catch (const hv::Error&) {
  }
  return 0;
}
