// Writes ROS bags in librealsense's recorder layout with librosbag, for the reader's tests and fuzz seeds:
// /file_version, the depth sensor's Depth Units option, the depth stream's camera info and images, and a
// colour stream beside it (realsense_msgs' stream info and metadata topics are left out: HandView reads
// neither).
#pragma once

#include "hv/core/CameraIntrinsics.h"

#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float32.h>
#include <std_msgs/UInt32.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hv::test {

struct RealSenseBagTestFile {
  CameraIntrinsics camera;  // of the depth stream
  std::string encoding = "mono16";
  std::optional<float> depthUnitsM = 0.001f;
  bool depthStream = true;
  bool cameraInfo = true;
  bool colourStream = true;
  std::vector<double> distortion = {0, 0, 0, 0, 0};  // librealsense records the rectified depth's as zero
  std::int64_t firstStampUs = 1700000000123456;      // the frames' own timestamps, 33.333 ms apart
  std::int64_t frameIntervalUs = 33333;
  bool lz4 = false;  // RealSense Viewer compresses its recordings' chunks

  static ros::Time time(std::int64_t us) {
    return ros::Time(static_cast<std::uint32_t>(us / 1000000), (us % 1000000) * 1000);
  }

  // Frame i's depth values (camera.width * camera.height, in depth units) from `rawOfFrame(i)`.
  void write(const std::string& path, int frames,
             const std::function<std::vector<std::uint16_t>(int)>& rawOfFrame) const {
    rosbag::Bag bag;
    bag.open(path, rosbag::bagmode::Write);
    if (lz4) bag.setCompression(rosbag::compression::LZ4);
    const ros::Time start(0, 1);  // librealsense writes the static description at the file's first instant
    std_msgs::UInt32 version;
    version.data = 4;
    bag.write("/file_version", start, version);
    if (depthUnitsM) {
      std_msgs::Float32 units;
      units.data = *depthUnitsM;
      bag.write("/device_0/sensor_0/option/Depth Units/value", start, units);
    }
    if (cameraInfo && depthStream) {
      sensor_msgs::CameraInfo info;
      info.width = static_cast<std::uint32_t>(camera.width);
      info.height = static_cast<std::uint32_t>(camera.height);
      info.K = {camera.fx, 0, camera.u0, 0, camera.fy, camera.v0, 0, 0, 1};
      info.D = distortion;
      info.distortion_model = "Brown Conrady";
      bag.write("/device_0/sensor_0/Depth_0/info/camera_info", start, info);
    }
    for (int i = 0; i < frames; ++i) {
      const ros::Time recorded(0, 1 + static_cast<std::uint32_t>(i) * 33333333u);
      if (colourStream) {
        sensor_msgs::Image colour;
        colour.width = 8, colour.height = 6, colour.encoding = "rgb8", colour.step = 24;
        colour.data.assign(24 * 6, static_cast<std::uint8_t>(i));
        colour.header.stamp = time(firstStampUs + i * frameIntervalUs);
        bag.write("/device_0/sensor_1/Color_0/image/data", recorded, colour);
      }
      if (!depthStream) continue;
      const std::vector<std::uint16_t> raw = rawOfFrame(i);
      sensor_msgs::Image image;
      image.width = static_cast<std::uint32_t>(camera.width);
      image.height = static_cast<std::uint32_t>(camera.height);
      image.encoding = encoding;
      image.is_bigendian = 0;
      image.step = image.width * 2;
      image.data.resize(raw.size() * 2);
      for (size_t k = 0; k < raw.size(); ++k) {
        image.data[2 * k] = static_cast<std::uint8_t>(raw[k] & 0xFF);
        image.data[2 * k + 1] = static_cast<std::uint8_t>(raw[k] >> 8);
      }
      image.header.seq = static_cast<std::uint32_t>(i);
      image.header.stamp = time(firstStampUs + i * frameIntervalUs);
      bag.write("/device_0/sensor_0/Depth_0/image/data", recorded, image);
    }
    bag.close();
  }
};

}  // namespace hv::test
