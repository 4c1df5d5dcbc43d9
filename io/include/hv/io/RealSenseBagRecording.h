// RealSense recordings (.bag, as RealSense Viewer and librealsense's recorder write them): the ROS bag's
// depth stream (/device_N/sensor_N/Depth_N/image/data, mono16 or 16UC1), its intrinsics from
// .../Depth_N/info/camera_info and the depth units from .../option/Depth Units/value. Colour, infrared, IMU
// and metadata topics are ignored. Read with ROS's librosbag_storage; no ROS type appears here.
#pragma once

#include "hv/io/RecordingSource.h"

#include <cstdint>
#include <memory>
#include <string>

namespace hv {

class RealSenseBagRecording : public RecordingSource {
 public:
  // Reads the bag's index, the camera info, the depth units and the first depth image (to check its
  // encoding). Throws hv::Error naming the file: not a bag, truncated or unindexed, no depth stream (a
  // colour-only recording), no camera info, a depth unit that is zero, negative or not a number, or depth
  // images of another encoding or size.
  explicit RealSenseBagRecording(const std::string& path);
  ~RealSenseBagRecording() override;
  RealSenseBagRecording(const RealSenseBagRecording&) = delete;
  RealSenseBagRecording& operator=(const RealSenseBagRecording&) = delete;

  static bool looksLikeRealSenseBag(const std::string& path);  // *.bag or a file starting "#ROSBAG V2.0"

  std::string name() const override;
  int frameCount() const override;
  // The depth image in millimetres (its values times the depth units). Safe from several threads (the bag
  // is read under a lock).
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override;

  // The frame's timestamp in microseconds, as librealsense reports it (the image header's stamp).
  std::int64_t timestampUs(int index) const;
  double depthUnitMm() const;
  // "/device_0/sensor_0/Depth_0 (mono16 640x480, 1 mm units)" for `handview info`.
  std::string streamDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hv
