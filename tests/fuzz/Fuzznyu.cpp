// NYU's joint_data.mat, read through libmatio beside one depth image: the ground truth of every frame,
// or an hv::Error naming the file.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/NyuRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  // The reader lists the depth images to know the frame count; they are not decoded here.
  static const std::string image = hv::fuzz::writeFile("depth_1_0000001.png", "", 0);
  hv::fuzz::writeInput("joint_data.mat", data, size);
  try {
    const hv::NyuRecording recording(hv::fuzz::folder());
    (void)recording.frameCount();
  } catch (const hv::Error&) {
  }
  return 0;
}
