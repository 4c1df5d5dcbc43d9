// Depth PNG reading and writing through OpenCV's imgcodecs.
#include "hv/io/DepthImageFile.h"

#include "PngWriter.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

namespace hv {
namespace {

cv::Mat readUnchanged(const std::string& path) {
  if (!FileSystem::exists(path)) throw Error(path + ": no such file");
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode image (" + e.what() + ")");
  }
  if (image.empty()) throw Error(path + ": not a readable image (truncated or corrupt?)");
  return image;
}

void checkSize(const std::string& path, const cv::Mat& image, const CameraIntrinsics& intrinsics) {
  if (image.cols != intrinsics.width || image.rows != intrinsics.height) {
    throw Error(path + ": is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                ", the camera expects " + std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
}

}  // namespace

DepthFrame DepthImageFile::read(const std::string& path, const std::optional<CameraIntrinsics>& camera) {
  const cv::Mat image = readUnchanged(path);
  const CameraIntrinsics intrinsics = camera ? *camera : cameraForSize(image.cols, image.rows);
  if (image.channels() != 1) {
    throw Error(path + ": has " + std::to_string(image.channels()) + " channels, a depth image has one");
  }
  if (image.depth() != CV_16U) throw Error(path + ": is not a 16-bit image (depth must be 16-bit millimetres)");
  checkSize(path, image, intrinsics);
  DepthFrame frame;
  frame.name = FileSystem::fileName(path);
  frame.intrinsics = intrinsics;
  frame.depthMm.resize(static_cast<size_t>(image.cols) * image.rows);
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<std::uint16_t>(v);
    for (int u = 0; u < image.cols; ++u) frame.depthMm[static_cast<size_t>(v) * image.cols + u] = row[u];
  }
  return frame;
}

DepthFrame DepthImageFile::readPackedRgb(const std::string& path, const CameraIntrinsics& intrinsics) {
  const cv::Mat image = readUnchanged(path);
  if (image.channels() != 3 || image.depth() != CV_8U) {
    throw Error(path + ": NYU depth images are 8-bit RGB with depth = (G << 8) | B; this one is not");
  }
  checkSize(path, image, intrinsics);
  DepthFrame frame;
  frame.name = FileSystem::fileName(path);
  frame.intrinsics = intrinsics;
  frame.depthMm.resize(static_cast<size_t>(image.cols) * image.rows);
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<cv::Vec3b>(v);  // OpenCV's order: B, G, R
    for (int u = 0; u < image.cols; ++u) {
      frame.depthMm[static_cast<size_t>(v) * image.cols + u] = static_cast<float>((row[u][1] << 8) | row[u][0]);
    }
  }
  return frame;
}

void DepthImageFile::write(const std::string& path, const DepthFrame& frame) {
  frame.validate();
  cv::Mat image(frame.height(), frame.width(), CV_16UC1);
  for (int v = 0; v < frame.height(); ++v) {
    auto* row = image.ptr<std::uint16_t>(v);
    for (int u = 0; u < frame.width(); ++u) {
      row[u] = static_cast<std::uint16_t>(std::min(65535.0f, std::nearbyint(frame.at(u, v))));
    }
  }
  io::writePngAtomically(path, image);
}

}  // namespace hv
