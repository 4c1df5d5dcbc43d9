// RealSense .bag recordings through librosbag_storage: the bag's index gives every depth message without
// reading it; a frame is one message read under a lock. The only file of HandView that includes ROS.
#include "hv/io/RealSenseBagRecording.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Log.h"

#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float32.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <regex>
#include <sstream>
#include <vector>

namespace hv {

namespace {

// librealsense's topic names (ros_topic in its src/media/ros/ros_file_format.h, file version 3 and later).
const std::regex kDepthImageTopic(R"(^/device_(\d+)/sensor_(\d+)/Depth_(\d+)/image/data$)");
const std::regex kImageTopic(R"(^/device_\d+/sensor_\d+/([A-Za-z]+)_\d+/image/data$)");

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

std::uint32_t littleEndian32(const unsigned char* b) {
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

// librosbag allocates whatever length a record claims before it reads it: the top-level records (the
// file header, chunks, index data, connections, chunk infos) are walked first, and a length past the end of
// the file, an outsized header or a chunk that claims to unpack to far more than it holds is refused here.
void checkRecordLengths(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be opened");
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  char magic[13] = {};
  if (!in.read(magic, sizeof magic) || std::string(magic, sizeof magic) != "#ROSBAG V2.0\n")
    throw Error(path + ": not a readable ROS bag (no '#ROSBAG V2.0' line)");
  const std::string cut = path + ": not a readable ROS bag, or one cut short (a record ends past the end of the file)";
  for (std::uint64_t at = sizeof magic; at < size;) {
    unsigned char length[4];
    in.seekg(static_cast<std::streamoff>(at));
    if (size - at < 8 || !in.read(reinterpret_cast<char*>(length), 4)) throw Error(cut);
    const std::uint64_t headerBytes = littleEndian32(length);
    if (headerBytes > (1u << 20))
      throw Error(path + ": damaged (a record header of " + std::to_string(headerBytes) + " bytes)");
    if (headerBytes + 8 > size - at) throw Error(cut);
    std::string header(headerBytes, '\0');
    if (!in.read(header.data(), static_cast<std::streamsize>(headerBytes)) ||
        !in.read(reinterpret_cast<char*>(length), 4))
      throw Error(cut);
    const std::uint64_t dataBytes = littleEndian32(length);
    if (dataBytes > size - at - 8 - headerBytes) throw Error(cut);
    // The header's fields: a 4-byte length, then "name=value".
    bool chunk = false;
    std::uint64_t unpackedBytes = 0;
    for (size_t f = 0; f + 4 <= header.size();) {
      const std::uint64_t fieldBytes = littleEndian32(reinterpret_cast<const unsigned char*>(header.data() + f));
      if (fieldBytes > header.size() - f - 4) throw Error(path + ": damaged (a record header field)");
      const std::string field = header.substr(f + 4, fieldBytes);
      if (field.size() == 4 && field.compare(0, 3, "op=") == 0 && field[3] == 0x05) chunk = true;
      if (field.size() == 9 && field.compare(0, 5, "size=") == 0)
        unpackedBytes = littleEndian32(reinterpret_cast<const unsigned char*>(field.data() + 5));
      f += 4 + fieldBytes;
    }
    if (chunk && unpackedBytes > 256 * dataBytes + (1u << 20))
      throw Error(path + ": damaged (a chunk of " + std::to_string(dataBytes) + " bytes claims to unpack to " +
                  std::to_string(unpackedBytes) + ")");
    at += 8 + headerBytes + dataBytes;
  }
}

}  // namespace

struct RealSenseBagRecording::Impl {
  std::string path;
  std::unique_ptr<rosbag::Bag> bag;
  std::vector<rosbag::MessageInstance> depth;
  std::string stream;  // "/device_0/sensor_0/Depth_0"
  std::string encoding;
  CameraIntrinsics camera;
  double unitMm = 1;
  mutable std::mutex lock;  // rosbag::Bag reads through one file position

  boost::shared_ptr<sensor_msgs::Image> image(int index) const {
    std::lock_guard<std::mutex> guard(lock);
    try {
      boost::shared_ptr<sensor_msgs::Image> image = depth[index].instantiate<sensor_msgs::Image>();
      if (!image) throw Error(path + ": depth frame " + std::to_string(index) + " is not a sensor_msgs/Image");
      return image;
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(path + ": depth frame " + std::to_string(index) + " cannot be read (" + e.what() + ")");
    }
  }
};

RealSenseBagRecording::RealSenseBagRecording(const std::string& path) : impl_(std::make_unique<Impl>()) {
  static std::once_flag quiet;
  // console_bridge would print rosbag's complaints about a damaged file; our errors say it instead.
  std::call_once(quiet, [] { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); });
  Impl& d = *impl_;
  d.path = path;
  d.bag = std::make_unique<rosbag::Bag>();
  checkRecordLengths(path);
  try {
    d.bag->open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable ROS bag, or one cut short (" + e.what() + ")");
  }

  std::string depthTopic;
  std::vector<std::string> otherImages;
  try {
    rosbag::View all(*d.bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      std::smatch m;
      if (std::regex_match(c->topic, m, kDepthImageTopic) && c->datatype == "sensor_msgs/Image") {
        if (depthTopic.empty() || c->topic < depthTopic) depthTopic = c->topic;
      } else if (std::regex_match(c->topic, m, kImageTopic)) {
        otherImages.push_back(m[1]);
      }
    }
  } catch (const std::exception& e) {
    throw Error(path + ": the bag's index cannot be read (" + e.what() + ")");
  }
  if (depthTopic.empty()) {
    std::string streams;
    for (const std::string& s : otherImages) streams += (streams.empty() ? "" : ", ") + s;
    throw Error(path + ": holds no RealSense depth stream (/device_N/sensor_N/Depth_N/image/data)" +
                (streams.empty() ? std::string() : "; its image streams are " + streams));
  }
  d.stream = depthTopic.substr(0, depthTopic.size() - std::string("/image/data").size());
  const std::string sensor = d.stream.substr(0, d.stream.rfind('/'));

  try {
    for (const rosbag::MessageInstance& m : rosbag::View(*d.bag, rosbag::TopicQuery(depthTopic))) d.depth.push_back(m);
    if (d.depth.empty()) throw Error(path + ": the depth stream " + d.stream + " holds no frames");
    if (d.depth.size() > static_cast<size_t>(std::numeric_limits<int>::max())) throw Error(path + ": too many frames");

    const std::string infoTopic = d.stream + "/info/camera_info";
    boost::shared_ptr<sensor_msgs::CameraInfo> info;
    for (const rosbag::MessageInstance& m : rosbag::View(*d.bag, rosbag::TopicQuery(infoTopic))) {
      info = m.instantiate<sensor_msgs::CameraInfo>();
      if (info) break;
    }
    if (!info) throw Error(path + ": holds no camera info for its depth stream (" + infoTopic + ")");
    d.camera.fx = info->K[0];
    d.camera.u0 = info->K[2];
    d.camera.fy = info->K[4];
    d.camera.v0 = info->K[5];
    d.camera.width = static_cast<int>(info->width);
    d.camera.height = static_cast<int>(info->height);
    if (!(d.camera.fx > 0) || !(d.camera.fy > 0) || !std::isfinite(d.camera.u0) || !std::isfinite(d.camera.v0) ||
        d.camera.width <= 0 || d.camera.height <= 0 || d.camera.width > 16384 || d.camera.height > 16384) {
      throw Error(path + ": the depth stream's camera info is not a camera (" + infoTopic + ")");
    }
    bool distorted = false;
    for (double c : info->D) distorted = distorted || c != 0;
    // librealsense rectifies its depth streams and records their model with zero coefficients.
    if (distorted) Log::warning(path + ": the depth stream's " + info->distortion_model + " distortion is not removed");

    const std::string unitsTopic = sensor + "/option/Depth Units/value";
    bool unitsFound = false;
    for (const rosbag::MessageInstance& m : rosbag::View(*d.bag, rosbag::TopicQuery(unitsTopic))) {
      const boost::shared_ptr<std_msgs::Float32> units = m.instantiate<std_msgs::Float32>();
      if (!units) continue;
      const double metres = units->data;
      if (!std::isfinite(metres) || metres <= 0 || metres > 1) {
        throw Error(path + ": the depth units (" + inQuotes(unitsTopic) + ") are " + std::to_string(metres) +
                    " m, which measures no depth");
      }
      // To the nanometre: the float's 0.001f is 1.00000005 mm, which would put 400.00002 where 400 was measured.
      d.unitMm = std::round(metres * 1e9) / 1e6;
      unitsFound = true;
      break;
    }
    if (!unitsFound) Log::warning(path + ": records no depth units (" + unitsTopic + "); taking 1 mm, the D400's");
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": damaged (" + std::string(e.what()) + ")");
  }

  const boost::shared_ptr<sensor_msgs::Image> first = d.image(0);
  d.encoding = first->encoding;
  if (d.encoding != "mono16" && d.encoding != "16UC1") {
    throw Error(path + ": the depth stream's images are " + inQuotes(d.encoding) +
                ", not 16-bit depth (mono16 or 16UC1)");
  }
  if (static_cast<int>(first->width) != d.camera.width || static_cast<int>(first->height) != d.camera.height) {
    throw Error(path + ": the depth images are " + std::to_string(first->width) + "x" + std::to_string(first->height) +
                " but the camera info says " + std::to_string(d.camera.width) + "x" + std::to_string(d.camera.height));
  }
}

RealSenseBagRecording::~RealSenseBagRecording() = default;

bool RealSenseBagRecording::looksLikeRealSenseBag(const std::string& path) {
  if (!FileSystem::isFile(path)) return false;
  std::string extension = FileSystem::extension(path);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".bag") return true;
  char magic[12] = {};
  std::ifstream(path, std::ios::binary).read(magic, sizeof magic);
  return std::string(magic, sizeof magic) == "#ROSBAG V2.0";
}

std::string RealSenseBagRecording::name() const { return FileSystem::fileName(impl_->path); }
int RealSenseBagRecording::frameCount() const { return static_cast<int>(impl_->depth.size()); }
CameraIntrinsics RealSenseBagRecording::intrinsics() const { return impl_->camera; }
double RealSenseBagRecording::depthUnitMm() const { return impl_->unitMm; }

std::string RealSenseBagRecording::streamDescription() const {
  std::ostringstream s;
  s << impl_->stream << " (" << impl_->encoding << " " << impl_->camera.width << "x" << impl_->camera.height << ", "
    << impl_->unitMm << " mm units)";
  return s.str();
}

std::int64_t RealSenseBagRecording::timestampUs(int index) const {
  if (index < 0 || index >= frameCount()) throw Error(impl_->path + ": no frame " + std::to_string(index));
  const ros::Time stamp = impl_->image(index)->header.stamp;
  return static_cast<std::int64_t>(stamp.sec) * 1000000 + stamp.nsec / 1000;
}

DepthFrame RealSenseBagRecording::frame(int index) const {
  const Impl& d = *impl_;
  if (index < 0 || index >= frameCount()) {
    throw Error(d.path + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  const boost::shared_ptr<sensor_msgs::Image> image = d.image(index);
  const std::string what = d.path + ": depth frame " + std::to_string(index);
  if (image->encoding != d.encoding) throw Error(what + " is " + inQuotes(image->encoding) + ", not " + d.encoding);
  const auto width = static_cast<std::uint64_t>(d.camera.width), height = static_cast<std::uint64_t>(d.camera.height);
  if (image->width != width || image->height != height)
    throw Error(what + " is " + std::to_string(image->width) + "x" + std::to_string(image->height));
  if (image->step < width * 2 || image->data.size() < static_cast<std::uint64_t>(image->step) * height)
    throw Error(what + " holds " + std::to_string(image->data.size()) + " bytes, too few for its size");
  DepthFrame frame;
  frame.name = name() + " frame " + std::to_string(index);
  frame.intrinsics = d.camera;
  frame.depthMm.resize(width * height);
  const int high = image->is_bigendian ? 0 : 1;
  for (std::uint64_t v = 0; v < height; ++v) {
    const std::uint8_t* row = image->data.data() + v * image->step;
    for (std::uint64_t u = 0; u < width; ++u) {
      const unsigned raw = (row[2 * u + high] << 8) | row[2 * u + 1 - high];
      frame.depthMm[v * width + u] = static_cast<float>(raw * d.unitMm);
    }
  }
  return frame;
}

}  // namespace hv
