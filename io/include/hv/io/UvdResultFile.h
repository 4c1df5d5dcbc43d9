// The community's result/label text format: one frame per line, u v d for each joint.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hv {

class UvdResultFile {
 public:
  // Every line must hold 3*J finite numbers (J from the first line, or `joints` when > 0). A line with
  // `skipLeadingName` may start with an image name (ICVL's test_seq_*.txt). Errors name file and line.
  static std::vector<Eigen::MatrixX3d> read(const std::string& path, int joints = -1, bool skipLeadingName = false);
  // "%.3f" values separated by spaces, as the official result files; written atomically.
  static void write(const std::string& path, const std::vector<Eigen::MatrixX3d>& uvd);
};

}  // namespace hv
