// PNG folders and single images as recordings, and the format detection of openRecording().
#include "hv/io/PngSequenceRecording.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/AzureKinectRecording.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/Hands2019Recording.h"
#include "hv/io/IcvlRecording.h"
#include "hv/io/MsraRecording.h"
#include "hv/io/NyuRecording.h"
#include "hv/io/RealSenseBagRecording.h"
#include "hv/io/SyntheticRecordingSource.h"

namespace hv {

PngSequenceRecording::PngSequenceRecording(std::string name, std::vector<std::string> files,
                                           const std::optional<CameraIntrinsics>& camera)
    : name_(std::move(name)), files_(std::move(files)) {
  if (files_.empty()) throw Error(name_ + ": holds no depth images (*.png)");
  intrinsics_ = camera ? *camera : DepthImageFile::read(files_.front()).intrinsics;
}

DepthFrame PngSequenceRecording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  return DepthImageFile::read(files_[index], intrinsics_);
}

std::unique_ptr<RecordingSource> openRecording(const std::string& path, const std::optional<CameraIntrinsics>& camera) {
  if (SyntheticRecordingSource::isUri(path)) return SyntheticRecordingSource::fromUri(path);
  if (IcvlRecording::looksLikeIcvl(path)) return std::make_unique<IcvlRecording>(path);
  if (Hands2019Recording::looksLikeHands2019(path)) return std::make_unique<Hands2019Recording>(path);
  if (AzureKinectRecording::looksLikeAzureKinect(path)) return std::make_unique<AzureKinectRecording>(path);
  if (RealSenseBagRecording::looksLikeRealSenseBag(path)) return std::make_unique<RealSenseBagRecording>(path);
  if (FileSystem::isDirectory(path)) {
    if (FileSystem::isFile(FileSystem::join(path, HandViewRecording::kManifest))) {
      return std::make_unique<HandViewRecording>(path);
    }
    if (NyuRecording::looksLikeNyu(path)) return std::make_unique<NyuRecording>(path);
    if (MsraRecording::looksLikeMsra(path)) return std::make_unique<MsraRecording>(path);
    std::vector<std::string> files;
    for (const std::string& name : FileSystem::listFiles(path, ".png")) files.push_back(FileSystem::join(path, name));
    if (files.empty()) throw Error(path + ": neither a HandView recording (recording.json) nor a folder of depth PNGs");
    return std::make_unique<PngSequenceRecording>(FileSystem::fileName(path), std::move(files), camera);
  }
  if (FileSystem::isFile(path) && FileSystem::extension(path) == ".png") {
    return std::make_unique<PngSequenceRecording>(FileSystem::fileName(path), std::vector<std::string>{path}, camera);
  }
  if (!FileSystem::exists(path)) throw Error(path + ": no such file or folder");
  throw Error(path +
              ": not a recording this version reads (a HandView recording folder, PNG folder, PNG image, RealSense "
              ".bag or Azure Kinect .mkv)");
}

}  // namespace hv
