// Any folder of 16-bit depth PNGs (RealSense, Azure Kinect, DexYCB, Hands2017/2019 exports), in name order.
#pragma once

#include "hv/io/RecordingSource.h"

#include <vector>

namespace hv {

class PngSequenceRecording : public RecordingSource {
 public:
  // `files` are paths; the camera defaults to the preset of the first image's size.
  PngSequenceRecording(std::string name, std::vector<std::string> files, const std::optional<CameraIntrinsics>& camera);

  std::string name() const override { return name_; }
  int frameCount() const override { return static_cast<int>(files_.size()); }
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override { return intrinsics_; }

 private:
  std::string name_;
  std::vector<std::string> files_;
  CameraIntrinsics intrinsics_;
};

}  // namespace hv
