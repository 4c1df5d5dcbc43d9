// The NYU hand dataset (a train/ or test/ folder): depth_1_*.png (depth = (G << 8) | B of the RGB
// image, mm) in file order, ground truth from joint_data.mat (joint_xyz of Kinect 1, the 14 evaluated
// joints of 36, y negated into our y-down camera frame). Read with libmatio.
#pragma once

#include "hv/io/RecordingSource.h"

#include <Eigen/Core>
#include <vector>

namespace hv {

class NyuRecording : public RecordingSource {
 public:
  // Reads and checks all the ground truth at once. Throws hv::Error naming the folder or file: no
  // depth_1_*.png, an unreadable, truncated or corrupt joint_data.mat, one whose joint_xyz does not hold
  // 36 joints for every frame or claims more than the file holds, or a joint of a frame that is not
  // finite or not in front of the camera (naming the frame and its depth image).
  explicit NyuRecording(const std::string& folder);
  static bool looksLikeNyu(const std::string& folder);  // joint_data.mat beside depth_1_*.png

  std::string name() const override { return name_; }
  int frameCount() const override { return static_cast<int>(files_.size()); }
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override;
  std::string jointLayout() const override;

 private:
  std::string name_;
  std::vector<std::string> files_;
  std::vector<Eigen::MatrixX3d> joints_;  // per frame, 14 x 3, y down
};

}  // namespace hv
