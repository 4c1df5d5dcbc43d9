// Atomic PNG writing with OpenCV.
#include "PngWriter.h"

#include "hv/core/AtomicFile.h"

#include <opencv2/imgcodecs.hpp>

namespace hv::io {

void writePngAtomically(const std::string& path, const cv::Mat& image) {
  const std::string temporary = AtomicFile::temporaryPath(path, ".part.png");  // imwrite picks PNG by suffix
  bool written = false;
  try {
    written = cv::imwrite(temporary, image);
  } catch (const cv::Exception& e) {
    AtomicFile::abandon(temporary, path, std::string("cannot write (") + e.what() + ")");
  }
  if (!written) AtomicFile::abandon(temporary, path, "cannot write");
  AtomicFile::commit(temporary, path);
}

}  // namespace hv::io
