#include "hv/io/Hands2019Recording.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"

namespace hv {
namespace {
constexpr const char* kAnnotation = "training_joint_annotation.txt";
}  // namespace

bool Hands2019Recording::looksLikeHands2019(const std::string& path) {
  if (FileSystem::isDirectory(path)) return FileSystem::isFile(FileSystem::join(path, kAnnotation));
  return FileSystem::isFile(path) && FileSystem::fileName(path).find("joint_annotation") != std::string::npos;
}

Hands2019Recording::Hands2019Recording(const std::string& path)
    : LabelledImageRecording("Hands2019 " + FileSystem::fileName(path)) {
  const std::string file = FileSystem::isDirectory(path) ? FileSystem::join(path, kAnnotation) : path;
  const std::string base = FileSystem::parent(file);
  std::string images = base;
  for (const char* sub : {"training_images", "images"}) {
    if (FileSystem::isDirectory(FileSystem::join(base, sub))) images = FileSystem::join(base, sub);
  }
  readLabels(file, 63, "Hands2019 has 21 joints x (x y z)",
             [&](const std::string& image, const std::vector<double>& v) {
               frames_.push_back({FileSystem::join(images, image),
                                  Eigen::Map<const Eigen::Matrix<double, 21, 3, Eigen::RowMajor>>(v.data())});
             });
  if (frames_.empty()) throw Error(file + ": lists no frames");
}

CameraIntrinsics Hands2019Recording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Hands2019); }
std::string Hands2019Recording::jointLayout() const { return JointLayout::hands2019().name; }

}  // namespace hv
