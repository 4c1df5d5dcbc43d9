#include "hv/IcvlRecording.h"

#include "hv/DepthImageFile.h"
#include "hv/Error.h"
#include "hv/FileSystem.h"
#include "hv/JointLayout.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hv {
namespace {
std::vector<std::string> labelFilesIn(const std::string& folder) {
  for (const std::string& sub : {std::string("Testing"), std::string(".")}) {
    const std::string a = FileSystem::join(FileSystem::join(folder, sub), "test_seq_1.txt");
    const std::string b = FileSystem::join(FileSystem::join(folder, sub), "test_seq_2.txt");
    if (FileSystem::isFile(a)) return FileSystem::isFile(b) ? std::vector<std::string>{a, b} : std::vector<std::string>{a};
  }
  for (const std::string& sub : {std::string("Training"), std::string(".")}) {
    const std::string l = FileSystem::join(FileSystem::join(folder, sub), "labels.txt");
    if (FileSystem::isFile(l)) return {l};
  }
  return {};
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}
}  // namespace

bool IcvlRecording::looksLikeIcvl(const std::string& path) {
  if (FileSystem::isDirectory(path)) return !labelFilesIn(path).empty();
  const std::string name = FileSystem::fileName(path);
  return FileSystem::isFile(path) && (name.rfind("test_seq_", 0) == 0 || name == "labels.txt");
}

IcvlRecording::IcvlRecording(const std::string& path) : name_("ICVL " + FileSystem::fileName(path)) {
  const std::vector<std::string> labels = FileSystem::isDirectory(path) ? labelFilesIn(path) : std::vector<std::string>{path};
  if (labels.empty()) throw Error(path + ": no ICVL label file (Testing/test_seq_1.txt or labels.txt)");
  for (const std::string& l : labels) readLabels(l);
  if (frames_.empty()) throw Error(path + ": the label files list no frames");
}

void IcvlRecording::readLabels(const std::string& labelFile) {
  std::ifstream in(labelFile);
  if (!in) throw Error(labelFile + ": missing or unreadable");
  const std::string depthFolder = FileSystem::join(folderOf(labelFile), "Depth");
  const CameraIntrinsics K = intrinsics();
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    Frame f;
    fields >> f.image;
    std::vector<double> values;
    std::string token;
    while (fields >> token) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) {
        throw Error(labelFile + ": line " + std::to_string(number) + ": '" + token + "' is not a finite number");
      }
      values.push_back(v);
    }
    if (values.size() != 48) {
      throw Error(labelFile + ": line " + std::to_string(number) + ": " + std::to_string(values.size()) +
                  " values after the image name, ICVL has 16 joints x (u v d) = 48");
    }
    f.xyzMm.resize(16, 3);
    for (int j = 0; j < 16; ++j) {
      f.xyzMm.row(j) = K.uvdToXyz({values[3 * j], values[3 * j + 1], values[3 * j + 2]}).transpose();
    }
    f.image = FileSystem::join(depthFolder, f.image);
    frames_.push_back(std::move(f));
  }
}

CameraIntrinsics IcvlRecording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Icvl); }
std::string IcvlRecording::jointLayout() const { return JointLayout::icvl16().name; }

DepthFrame IcvlRecording::frame(int index) const {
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
