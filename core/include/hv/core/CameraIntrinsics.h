// Pinhole depth-camera intrinsics, UVD <-> XYZ conversion and the per-dataset presets.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hv {

// Datasets whose camera, cube size and hand-centre rule the method knows.
enum class Dataset { Nyu, Icvl, Hands2019, Msra, Generic };

std::string datasetName(Dataset dataset);
// Accepts the lower-case names used on the command line ("nyu", "icvl", "hands2019", "msra", "generic").
Dataset datasetFromName(const std::string& name);
std::vector<std::string> datasetNames();

// Camera frame: x right, y down, z forward, millimetres; pixels: u = column, v = row.
struct CameraIntrinsics {
  double fx = 0, fy = 0, u0 = 0, v0 = 0;
  int width = 0, height = 0;

  Eigen::Vector3d uvdToXyz(const Eigen::Vector3d& uvd) const;
  Eigen::Vector3d xyzToUvd(const Eigen::Vector3d& xyzMm) const;

  // The camera each dataset was recorded with, as the official implementation uses it (method.md §1.1).
  static CameraIntrinsics preset(Dataset dataset);
};

// Default crop cube edge (mm) of each dataset; NYU test frames >= 2440 use 5/6 of it (nyuTestCubeMm).
double defaultCubeMm(Dataset dataset);
double nyuTestCubeMm(int testFrameIndex);

}  // namespace hv
