// Writing depth views as PNG with OpenCV.
#include "hv/io/ViewImageWriter.h"

#include "PngWriter.h"
#include "hv/core/DepthColourMap.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace hv {
namespace {

cv::Vec3b colourOf(std::int32_t d, float nearMm, float farMm) {
  if (d <= 0) return {40, 36, 34};                                              // BGR dark grey: nothing was drawn here
  const auto rgb = depthColour((d - nearMm) / std::max(1.0f, farMm - nearMm));  // the studio's ramp
  return {rgb[2], rgb[1], rgb[0]};                                              // OpenCV stores BGR
}

cv::Mat colourMap(const std::int32_t* depthMm, int width, int height, float nearMm, float farMm) {
  cv::Mat image(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) image.at<cv::Vec3b>(v, u) = colourOf(depthMm[v * width + u], nearMm, farMm);
  }
  return image;
}

}  // namespace

void ViewImageWriter::writeDepth16(const std::string& path, const std::int32_t* depthMm, int width, int height) {
  cv::Mat image(height, width, CV_16UC1);
  for (int i = 0; i < width * height; ++i) {
    image.at<std::uint16_t>(i / width, i % width) = static_cast<std::uint16_t>(std::clamp(depthMm[i], 0, 65535));
  }
  io::writePngAtomically(path, image);
}

void ViewImageWriter::writeColour(const std::string& path, const std::int32_t* depthMm, int width, int height,
                                  float nearMm, float farMm) {
  io::writePngAtomically(path, colourMap(depthMm, width, height, nearMm, farMm));
}

void ViewImageWriter::writeContactSheet(const std::string& path, const std::vector<std::int32_t>& viewsMm, int views,
                                        int size, int columns, float nearMm, float farMm) {
  const int rows = (views + columns - 1) / columns, gap = 4;
  cv::Mat sheet(rows * (size + gap) + gap, columns * (size + gap) + gap, CV_8UC3, cv::Scalar(20, 20, 20));
  for (int n = 0; n < views; ++n) {
    const cv::Mat view = colourMap(viewsMm.data() + static_cast<size_t>(n) * size * size, size, size, nearMm, farMm);
    const cv::Point origin(gap + (n % columns) * (size + gap), gap + (n / columns) * (size + gap));
    view.copyTo(sheet(cv::Rect(origin.x, origin.y, size, size)));
    cv::putText(sheet, std::to_string(n), origin + cv::Point(5, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  }
  io::writePngAtomically(path, sheet);
}

}  // namespace hv
