#include "hv/Hands2019Recording.h"

#include "hv/DepthImageFile.h"
#include "hv/Error.h"
#include "hv/FileSystem.h"
#include "hv/JointLayout.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hv {
namespace {
constexpr const char* kAnnotation = "training_joint_annotation.txt";
std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}
}  // namespace

bool Hands2019Recording::looksLikeHands2019(const std::string& path) {
  if (FileSystem::isDirectory(path)) return FileSystem::isFile(FileSystem::join(path, kAnnotation));
  return FileSystem::isFile(path) && FileSystem::fileName(path).find("joint_annotation") != std::string::npos;
}

Hands2019Recording::Hands2019Recording(const std::string& path) : name_("Hands2019 " + FileSystem::fileName(path)) {
  const std::string file = FileSystem::isDirectory(path) ? FileSystem::join(path, kAnnotation) : path;
  std::ifstream in(file);
  if (!in) throw Error(file + ": missing or unreadable");
  const std::string base = folderOf(file);
  std::string images = base;
  for (const char* sub : {"training_images", "images"}) {
    if (FileSystem::isDirectory(FileSystem::join(base, sub))) images = FileSystem::join(base, sub);
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    Frame f;
    fields >> f.image;
    std::vector<double> values;
    for (std::string token; fields >> token;) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) {
        throw Error(file + ": line " + std::to_string(number) + ": '" + token + "' is not a finite number");
      }
      values.push_back(v);
    }
    if (values.size() != 63) {
      throw Error(file + ": line " + std::to_string(number) + ": " + std::to_string(values.size()) +
                  " values after the image name, Hands2019 has 21 joints x (x y z) = 63");
    }
    f.xyzMm = Eigen::Map<const Eigen::Matrix<double, 21, 3, Eigen::RowMajor>>(values.data());
    f.image = FileSystem::join(images, f.image);
    frames_.push_back(std::move(f));
  }
  if (frames_.empty()) throw Error(file + ": lists no frames");
}

CameraIntrinsics Hands2019Recording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Hands2019); }
std::string Hands2019Recording::jointLayout() const { return JointLayout::hands2019().name; }

DepthFrame Hands2019Recording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  const Frame& f = frames_[static_cast<size_t>(index)];
  DepthFrame d = DepthImageFile::read(f.image, intrinsics());
  d.groundTruthXyzMm = f.xyzMm;
  d.layoutName = jointLayout();
  return d;
}

}  // namespace hv
