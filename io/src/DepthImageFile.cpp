// Depth PNG reading and writing through OpenCV's imgcodecs.
#include "hv/DepthImageFile.h"

#include "hv/Error.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace hv {
namespace {

cv::Mat readUnchanged(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode image (" + e.what() + ")");
  }
  if (image.empty()) throw Error(path + ": not a readable image (truncated or corrupt?)");
  return image;
}

}  // namespace

DepthFrame DepthImageFile::read(const std::string& path, const CameraIntrinsics& intrinsics) {
  const cv::Mat image = readUnchanged(path);
  if (image.channels() != 1) {
    throw Error(path + ": has " + std::to_string(image.channels()) + " channels, a depth image has one");
  }
  if (image.depth() != CV_16U) throw Error(path + ": is not a 16-bit image (depth must be 16-bit millimetres)");
  if (image.cols != intrinsics.width || image.rows != intrinsics.height) {
    throw Error(path + ": is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + ", the camera expects " +
                std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
  DepthFrame frame;
  frame.name = std::filesystem::path(path).filename().string();
  frame.intrinsics = intrinsics;
  frame.depthMm.resize(static_cast<size_t>(image.cols) * image.rows);
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<std::uint16_t>(v);
    for (int u = 0; u < image.cols; ++u) frame.depthMm[static_cast<size_t>(v) * image.cols + u] = row[u];
  }
  return frame;
}

CameraIntrinsics DepthImageFile::guessIntrinsics(const std::string& path) {
  const cv::Mat image = readUnchanged(path);
  for (Dataset d : {Dataset::Nyu, Dataset::Icvl}) {
    const CameraIntrinsics K = CameraIntrinsics::preset(d);
    if (K.width == image.cols && K.height == image.rows) return K;
  }
  CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Generic);
  K.width = image.cols;
  K.height = image.rows;
  K.u0 = image.cols / 2.0;
  K.v0 = image.rows / 2.0;
  return K;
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
  const std::string temporary = path + ".part.png";
  bool written = false;
  try {
    written = cv::imwrite(temporary, image);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot write (" + e.what() + ")");
  }
  if (!written) throw Error(path + ": cannot write");
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw Error(path + ": cannot replace (" + ec.message() + ")");
  }
}

}  // namespace hv
