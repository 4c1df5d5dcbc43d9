// Success curves drawn with OpenCV's imgproc.
#include "hv/io/SuccessCurvePlot.h"

#include "hv/core/Error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace hv {

void SuccessCurvePlot::write(const std::string& path, const std::vector<MethodEvaluation>& methods) {
  const int width = 960, height = 600, left = 70, right = 290, top = 40, bottom = 60;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int plotW = width - left - right, plotH = height - top - bottom;
  auto toPixel = [&](double t, double s) {
    return cv::Point(left + int(t / 80.0 * plotW + 0.5), top + int((1 - s) * plotH + 0.5));
  };
  for (int t = 0; t <= 80; t += 10) {
    cv::line(image, toPixel(t, 0), toPixel(t, 1), cv::Scalar(225, 225, 225), 1);
    cv::putText(image, std::to_string(t), toPixel(t, 0) + cv::Point(-8, 22), cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0},
                1, cv::LINE_AA);
  }
  for (int s = 0; s <= 100; s += 20) {
    cv::line(image, toPixel(0, s / 100.0), toPixel(80, s / 100.0), cv::Scalar(225, 225, 225), 1);
    cv::putText(image, std::to_string(s), toPixel(0, s / 100.0) + cv::Point(-34, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  cv::rectangle(image, toPixel(0, 1), toPixel(80, 0), cv::Scalar(0, 0, 0), 1);
  cv::putText(image, "maximum allowed distance to GT (mm)", {left + plotW / 2 - 150, height - 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(image, "% frames", {8, top - 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  static const cv::Scalar colours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                                       {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127}};
  for (size_t m = 0; m < methods.size(); ++m) {
    const cv::Scalar colour = colours[m % 8];
    const auto& curve = methods[m].successCurve;
    for (size_t t = 1; t < curve.size() && t <= 80; ++t) {
      cv::line(image, toPixel(double(t - 1), curve[t - 1]), toPixel(double(t), curve[t]), colour, 2, cv::LINE_AA);
    }
    const cv::Point legend(width - right + 15, top + 20 + int(m) * 24);
    cv::line(image, legend, legend + cv::Point(25, 0), colour, 3, cv::LINE_AA);
    cv::putText(image, methods[m].name.substr(0, 26), legend + cv::Point(32, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(path, image)) throw Error(path + ": cannot write the plot");
}

}  // namespace hv
