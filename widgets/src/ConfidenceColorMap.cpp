// Viridis sampled at seventeen evenly spaced points, interpolated linearly in between.
#include "hv/widgets/ConfidenceColorMap.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace hv::widgets {

namespace {
// Viridis (van der Walt, Smith and Firing's default colour map for matplotlib 2.0, released as CC0), at
// 0, 1/16, ..., 1: every sixteenth entry of its published 256-entry table. Between samples the map is
// close to linear in RGB, so seventeen suffice for glyph colours and legends.
constexpr std::array<std::array<unsigned char, 3>, 17> kViridis{{
    {0x44, 0x01, 0x54},
    {0x48, 0x18, 0x6a},
    {0x47, 0x2d, 0x7b},
    {0x42, 0x40, 0x86},
    {0x3b, 0x52, 0x8b},
    {0x33, 0x63, 0x8d},
    {0x2c, 0x72, 0x8e},
    {0x26, 0x82, 0x8e},
    {0x21, 0x91, 0x8c},
    {0x1f, 0xa0, 0x88},
    {0x28, 0xae, 0x80},
    {0x3f, 0xbc, 0x73},
    {0x5e, 0xc9, 0x62},
    {0x84, 0xd4, 0x4b},
    {0xad, 0xdc, 0x30},
    {0xd8, 0xe2, 0x19},
    {0xfd, 0xe7, 0x25},
}};

}  // namespace

std::array<unsigned char, 3> ConfidenceColorMap::rgb(double value) {
  const double v = std::isfinite(value) ? std::clamp(value, 0.0, 1.0) : 0.0;
  const double at = (kStart + (1 - kStart) * v) * (kViridis.size() - 1);
  const size_t i = std::min(static_cast<size_t>(at), kViridis.size() - 2);
  const double f = at - static_cast<double>(i);
  std::array<unsigned char, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<unsigned char>(std::lround((1 - f) * kViridis[i][c] + f * kViridis[i + 1][c]));
  return out;
}

QColor ConfidenceColorMap::colour(double value) {
  const std::array<unsigned char, 3> c = rgb(value);
  return QColor(c[0], c[1], c[2]);
}

QImage ConfidenceColorMap::legendImage(int width, int height) {
  QImage image(std::max(1, width), std::max(1, height), QImage::Format_RGB32);
  for (int x = 0; x < image.width(); ++x) {
    const QRgb c = colour(image.width() > 1 ? double(x) / (image.width() - 1) : 1.0).rgb();
    for (int y = 0; y < image.height(); ++y) image.setPixel(x, y, c);
  }
  return image;
}

QString ConfidenceColorMap::title() {
  return QCoreApplication::translate("hv::widgets::ConfidenceColorMap", "view confidence");
}
QString ConfidenceColorMap::lowLabel() { return QCoreApplication::translate("hv::widgets::ConfidenceColorMap", "low"); }
QString ConfidenceColorMap::highLabel() {
  return QCoreApplication::translate("hv::widgets::ConfidenceColorMap", "high");
}

}  // namespace hv::widgets
