// An MSRA NNNNNN_depth.bin (header, hand box, float depths) beside a valid joint.txt: a depth frame
// whose every pixel is finite, or an hv::Error naming the file.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/MsraRecording.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const std::string labels = [] {
    std::ostringstream text;
    text << "1\n";
    for (int j = 0; j < 21; ++j) text << j << " " << 10 + j << " " << -300 << " ";
    text << "\n";
    return hv::fuzz::writeFile("joint.txt", text.str().data(), text.str().size());
  }();
  hv::fuzz::writeInput("000000_depth.bin", data, size);
  try {
    const hv::MsraRecording recording(hv::fuzz::folder());
    const hv::DepthFrame frame = recording.frame(0);
    if (frame.depthMm.size() != static_cast<size_t>(frame.width()) * frame.height()) std::abort();
    for (const float d : frame.depthMm)
      if (!std::isfinite(d) || d < 0) std::abort();
  } catch (const hv::Error&) {
  }
  return 0;
}
