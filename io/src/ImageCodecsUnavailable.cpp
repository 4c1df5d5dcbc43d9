// hv_io built without OpenCV (HV_WITH_OPENCV=OFF, the GPU machine has no Debian packages): everything
// that reads or writes images says so, naming the file; recordings of other kinds and results still work.
#include "hv/core/Error.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/SuccessCurvePlot.h"
#include "hv/io/VideoFile.h"
#include "hv/io/ViewImageWriter.h"

namespace hv {
namespace {
[[noreturn]] void unavailable(const std::string& path) {
  throw Error(path + ": this build of HandView has no image codecs (configured with HV_WITH_OPENCV=OFF)");
}
}  // namespace

DepthFrame DepthImageFile::read(const std::string& path, const std::optional<CameraIntrinsics>&) { unavailable(path); }
DepthFrame DepthImageFile::readPackedRgb(const std::string& path, const CameraIntrinsics&) { unavailable(path); }
void DepthImageFile::write(const std::string& path, const DepthFrame&) { unavailable(path); }
void SuccessCurvePlot::write(const std::string& path, const std::vector<MethodEvaluation>&) { unavailable(path); }
void ViewImageWriter::writeDepth16(const std::string& path, const std::int32_t*, int, int) { unavailable(path); }
void ViewImageWriter::writeColour(const std::string& path, const std::int32_t*, int, int, float, float) {
  unavailable(path);
}
void ViewImageWriter::writeContactSheet(const std::string& path, const std::vector<std::int32_t>&, int, int, int, float,
                                        float) {
  unavailable(path);
}

struct VideoFile::Impl {};
VideoFile::VideoFile(const std::string& path, int, int, double) { unavailable(path); }
VideoFile::~VideoFile() = default;
void VideoFile::add(const std::uint8_t*, int) {}
void VideoFile::close() {}
int VideoFile::frameCount(const std::string& path) { unavailable(path); }

}  // namespace hv
