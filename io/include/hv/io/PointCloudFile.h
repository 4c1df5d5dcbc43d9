// Point clouds of frames and crops (original camera, mm) and their export to PCD and PLY with PCL.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/HandCrop.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hv {

class PointCloudFile {
 public:
  // Every measured pixel back-projected with the frame's camera.
  static std::vector<Eigen::Vector3f> fromFrame(const DepthFrame& frame);
  // Every hand pixel of a 176x176 crop, back-projected through crop_trans and the camera.
  static std::vector<Eigen::Vector3f> fromCrop(const HandCrop& crop, const CameraIntrinsics& intrinsics);
  // A voxel grid's centroids (leaf edge in mm): for drawing large clouds.
  static std::vector<Eigen::Vector3f> downsampled(const std::vector<Eigen::Vector3f>& points, float leafMm);
  // Binary PCD or PLY by the extension (.pcd, .ply), written atomically; hv::Error naming the file.
  static void write(const std::string& path, const std::vector<Eigen::Vector3f>& points);
  // Reads a PCD or PLY file's xyz points (for tests and round trips).
  static std::vector<Eigen::Vector3f> read(const std::string& path);
};

}  // namespace hv
