// The MSRA hand gesture dataset (Sun et al. 2015): a gesture folder of NNNNNN_depth.bin files (six int32
// header values image width, height, and the hand box left, top, right, bottom, then the box's depths as
// float32 mm, row by row) and joint.txt (the frame count, then per frame 21 joints x y z with y up and z
// negative). Joints come out in the HandView-21 order and our camera frame (y down, z forward).
#pragma once

#include "hv/io/RecordingSource.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace hv {

class MsraRecording : public RecordingSource {
 public:
  // Reads and checks joint.txt at once (one frame per line, each joint finite and in front of the camera);
  // a .bin is checked when its frame is read: errors name the file and the line or frame.
  explicit MsraRecording(const std::string& folder);
  static bool looksLikeMsra(const std::string& folder);  // joint.txt beside *_depth.bin

  std::string name() const override { return name_; }
  int frameCount() const override { return static_cast<int>(files_.size()); }
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override;
  std::string jointLayout() const override;
  // MSRA's order (wrist; index, middle, ring, little, thumb, each base to tip) -> HandView-21.
  static const std::array<int, 21>& msraToHandView21();

 private:
  std::string name_;
  std::vector<std::string> files_;
  std::vector<Eigen::MatrixX3d> joints_;
};

}  // namespace hv
