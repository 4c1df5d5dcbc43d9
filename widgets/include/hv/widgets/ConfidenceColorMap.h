// The colour map for view confidences, shared by the 3D scene and the gallery: viridis (perceptually
// uniform, readable by most colour-blind viewers), with its darkest end cut off so that the lowest
// confidence still stands out from the studio's dark background.
#pragma once

#include <QColor>
#include <QImage>
#include <QString>
#include <array>

namespace hv::widgets {

class ConfidenceColorMap {
 public:
  // Where in viridis a value of 0 lands: below it the map is too close to the background's lightness.
  static constexpr double kStart = 0.25;

  // `value` in [0, 1] (clamped): 0 the least confident view, 1 the most.
  static QColor colour(double value);
  static std::array<unsigned char, 3> rgb(double value);
  // A horizontal ramp from 0 (left) to 1 (right), for legends.
  static QImage legendImage(int width, int height);
  // The legend's caption and its ends, translated.
  static QString title();
  static QString lowLabel();
  static QString highLabel();
};

}  // namespace hv::widgets
