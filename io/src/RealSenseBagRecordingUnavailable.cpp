// hv_io built without librosbag_storage: RealSense bags are recognised but cannot be read.
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/RealSenseBagRecording.h"

#include <cctype>
#include <fstream>

namespace hv {

struct RealSenseBagRecording::Impl {};

RealSenseBagRecording::RealSenseBagRecording(const std::string& path) {
  throw Error(path + ": this build of HandView reads no RealSense .bag files (built without librosbag)");
}
RealSenseBagRecording::~RealSenseBagRecording() = default;
bool RealSenseBagRecording::looksLikeRealSenseBag(const std::string& path) {
  if (!FileSystem::isFile(path)) return false;
  std::string extension = FileSystem::extension(path);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".bag") return true;
  char magic[12] = {};
  std::ifstream(path, std::ios::binary).read(magic, sizeof magic);
  return std::string(magic, sizeof magic) == "#ROSBAG V2.0";
}
std::string RealSenseBagRecording::name() const { return {}; }
int RealSenseBagRecording::frameCount() const { return 0; }
DepthFrame RealSenseBagRecording::frame(int) const { throw Error("RealSense bags: unavailable"); }
CameraIntrinsics RealSenseBagRecording::intrinsics() const { return {}; }
std::int64_t RealSenseBagRecording::timestampUs(int) const { return 0; }
double RealSenseBagRecording::depthUnitMm() const { return 1; }
std::string RealSenseBagRecording::streamDescription() const { return {}; }

}  // namespace hv
