// hv_io built without libavformat or OpenCV: Azure Kinect recordings are recognised but cannot be read.
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/AzureKinectRecording.h"

#include <cctype>
#include <fstream>

namespace hv {

struct AzureKinectRecording::Impl {};

AzureKinectRecording::AzureKinectRecording(const std::string& path) {
  throw Error(path + ": this build of HandView reads no Azure Kinect recordings (.mkv; built without libavformat)");
}
AzureKinectRecording::~AzureKinectRecording() = default;
bool AzureKinectRecording::looksLikeAzureKinect(const std::string& path) {
  if (!FileSystem::isFile(path)) return false;
  std::string extension = FileSystem::extension(path);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".mkv") return true;
  // A Matroska file under another name: its EBML magic.
  char magic[4] = {};
  std::ifstream(path, std::ios::binary).read(magic, 4);
  return std::string(magic, 4) == std::string("\x1A\x45\xDF\xA3", 4);
}
std::string AzureKinectRecording::name() const { return {}; }
int AzureKinectRecording::frameCount() const { return 0; }
DepthFrame AzureKinectRecording::frame(int) const { throw Error("Azure Kinect recordings: unavailable"); }
CameraIntrinsics AzureKinectRecording::intrinsics() const { return {}; }
std::int64_t AzureKinectRecording::timestampUs(int) const { return 0; }
std::string AzureKinectRecording::streamDescription() const { return {}; }

}  // namespace hv
