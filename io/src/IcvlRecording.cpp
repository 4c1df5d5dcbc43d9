#include "hv/io/IcvlRecording.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"

namespace hv {
namespace {
std::vector<std::string> labelFilesIn(const std::string& folder) {
  for (const std::string& sub : {std::string("Testing"), std::string(".")}) {
    const std::string a = FileSystem::join(FileSystem::join(folder, sub), "test_seq_1.txt");
    const std::string b = FileSystem::join(FileSystem::join(folder, sub), "test_seq_2.txt");
    if (FileSystem::isFile(a))
      return FileSystem::isFile(b) ? std::vector<std::string>{a, b} : std::vector<std::string>{a};
  }
  for (const std::string& sub : {std::string("Training"), std::string(".")}) {
    const std::string l = FileSystem::join(FileSystem::join(folder, sub), "labels.txt");
    if (FileSystem::isFile(l)) return {l};
  }
  return {};
}

}  // namespace

bool IcvlRecording::looksLikeIcvl(const std::string& path) {
  if (FileSystem::isDirectory(path)) return !labelFilesIn(path).empty();
  const std::string name = FileSystem::fileName(path);
  return FileSystem::isFile(path) && (name.rfind("test_seq_", 0) == 0 || name == "labels.txt");
}

IcvlRecording::IcvlRecording(const std::string& path) : LabelledImageRecording("ICVL " + FileSystem::fileName(path)) {
  const std::vector<std::string> labels =
      FileSystem::isDirectory(path) ? labelFilesIn(path) : std::vector<std::string>{path};
  if (labels.empty()) throw Error(path + ": no ICVL label file (Testing/test_seq_1.txt or labels.txt)");
  const CameraIntrinsics K = intrinsics();
  for (const std::string& l : labels) {
    const std::string depthFolder = FileSystem::join(FileSystem::parent(l), "Depth");
    readLabels(l, 48, "ICVL has 16 joints x (u v d)", [&](const std::string& image, const std::vector<double>& v) {
      Frame f{FileSystem::join(depthFolder, image), Eigen::MatrixX3d(16, 3)};
      for (int j = 0; j < 16; ++j) f.xyzMm.row(j) = K.uvdToXyz({v[3 * j], v[3 * j + 1], v[3 * j + 2]}).transpose();
      frames_.push_back(std::move(f));
    });
  }
  if (frames_.empty()) throw Error(path + ": the label files list no frames");
}

CameraIntrinsics IcvlRecording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Icvl); }
std::string IcvlRecording::jointLayout() const { return JointLayout::icvl16().name; }

}  // namespace hv
