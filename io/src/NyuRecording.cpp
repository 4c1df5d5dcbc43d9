#include "hv/io/NyuRecording.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/io/DepthImageFile.h"

#include <matio.h>
#include <cmath>
#include <memory>

namespace hv {
namespace {

std::vector<std::string> depthFiles(const std::string& folder) {
  std::vector<std::string> files;
  for (const std::string& name : FileSystem::listFiles(folder, ".png")) {
    if (name.rfind("depth_1_", 0) == 0) files.push_back(FileSystem::join(folder, name));
  }
  return files;
}

// joint_xyz as MATLAB stores it: (kinects, frames, 36, 3), column-major; Kinect 1 only.
std::vector<Eigen::MatrixX3d> readJoints(const std::string& path, size_t frames) {
  std::unique_ptr<mat_t, decltype(&Mat_Close)> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY), &Mat_Close);
  if (!mat) throw Error(path + ": not a readable MATLAB file");
  std::unique_ptr<matvar_t, decltype(&Mat_VarFree)> var(Mat_VarRead(mat.get(), "joint_xyz"), &Mat_VarFree);
  if (!var) throw Error(path + ": has no variable joint_xyz");
  if (var->rank != 4 || var->dims[2] != 36 || var->dims[3] != 3 || var->dims[0] < 1) {
    throw Error(path + ": joint_xyz must be kinects x frames x 36 x 3");
  }
  if (var->class_type != MAT_C_DOUBLE && var->class_type != MAT_C_SINGLE)
    throw Error(path + ": joint_xyz is not numeric");
  const size_t kinects = var->dims[0], count = var->dims[1];
  if (count < frames) {
    throw Error(path + ": joint_xyz holds " + std::to_string(count) + " frames, the folder " + std::to_string(frames) +
                " depth images");
  }
  auto value = [&](size_t n, size_t j, size_t c) {
    const size_t i = 0 + kinects * (n + count * (j + 36 * c));
    return var->class_type == MAT_C_DOUBLE ? static_cast<const double*>(var->data)[i]
                                           : static_cast<double>(static_cast<const float*>(var->data)[i]);
  };
  std::vector<Eigen::MatrixX3d> out;
  const std::vector<int>& keep = JointLayout::nyu36ToNyu14();
  for (size_t n = 0; n < frames; ++n) {
    Eigen::MatrixX3d m(static_cast<Eigen::Index>(keep.size()), 3);
    for (size_t k = 0; k < keep.size(); ++k) {
      for (size_t c = 0; c < 3; ++c) {
        const double v = value(n, static_cast<size_t>(keep[k]), c);
        if (!std::isfinite(v)) throw Error(path + ": joint_xyz of frame " + std::to_string(n) + " is not finite");
        m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = c == 1 ? -v : v;  // NYU's y is up
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

bool NyuRecording::looksLikeNyu(const std::string& folder) {
  return FileSystem::isFile(FileSystem::join(folder, "joint_data.mat")) && !depthFiles(folder).empty();
}

NyuRecording::NyuRecording(const std::string& folder)
    : name_("NYU " + FileSystem::fileName(folder)), files_(depthFiles(folder)) {
  if (files_.empty()) throw Error(folder + ": holds no NYU depth images (depth_1_*.png)");
  joints_ = readJoints(FileSystem::join(folder, "joint_data.mat"), files_.size());
}

CameraIntrinsics NyuRecording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Nyu); }
std::string NyuRecording::jointLayout() const { return JointLayout::nyu14().name; }

DepthFrame NyuRecording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  DepthFrame f = DepthImageFile::readPackedRgb(files_[static_cast<size_t>(index)], intrinsics());
  f.groundTruthXyzMm = joints_[static_cast<size_t>(index)];
  f.layoutName = jointLayout();
  return f;
}

}  // namespace hv
