// The five skeletons the studio draws (ground truth, fused, a picked view's, corrected, and a second
// run's fused estimate to compare with): one look for each, shared by the 3D scene and the gallery so that
// a skeleton reads the same wherever it appears.
#pragma once

#include <QColor>
#include <QCoreApplication>
#include <QString>
#include <array>

namespace hv::widgets {

enum class SkeletonRole { Truth = 0, Fused = 1, Picked = 2, Corrected = 3, SecondRun = 4 };

struct SkeletonStyle {
  SkeletonRole role;
  // The per-finger palette (hv::fingerColour) instead of `rgb`: only the fused estimate, the method's
  // answer, keeps the fingers apart; the other three are one colour each so that they cannot be confused.
  bool perFinger;
  std::array<unsigned char, 3> rgb;  // when !perFinger; the legend's swatch colour otherwise
  float lineWidthPx;                 // bones, at a device pixel ratio of 1
  float jointSizePx;                 // joint diameter, at a device pixel ratio of 1
  const char* nameSource;            // untranslated; name() translates it
  // Joints as squares instead of balls: the second run's shape, so that it stays apart from the fused
  // estimate where colours are hard to tell (small joints, colour-blind eyes, a projector).
  bool squareJoints = false;

  QColor colour() const { return QColor(rgb[0], rgb[1], rgb[2]); }
  QString name() const { return QCoreApplication::translate("hv::widgets::SkeletonStyle", nameSource); }
};

// Ground truth: near-white, thin, small joints; fused: the finger palette, thick and solid; the picked
// view's: amber, medium; corrected: magenta with large joints; the second run: cyan, medium, with square
// joints (a hue none of the others or the finger palette uses).
inline constexpr std::array<SkeletonStyle, 5> kSkeletonStyles{{
    {SkeletonRole::Truth,
     false,
     {0xf0, 0xf0, 0xf0},
     1.5f,
     5.0f,
     QT_TRANSLATE_NOOP("hv::widgets::SkeletonStyle", "ground truth")},
    {SkeletonRole::Fused,
     true,
     {0x3c, 0xdc, 0x78},
     4.0f,
     8.0f,
     QT_TRANSLATE_NOOP("hv::widgets::SkeletonStyle", "fused estimate")},
    {SkeletonRole::Picked,
     false,
     {0xff, 0xb0, 0x00},
     2.5f,
     6.0f,
     QT_TRANSLATE_NOOP("hv::widgets::SkeletonStyle", "picked view")},
    {SkeletonRole::Corrected,
     false,
     {0xff, 0x3c, 0xc8},
     3.0f,
     12.0f,
     QT_TRANSLATE_NOOP("hv::widgets::SkeletonStyle", "corrected")},
    {SkeletonRole::SecondRun,
     false,
     {0x50, 0xdc, 0xff},
     2.5f,
     8.0f,
     QT_TRANSLATE_NOOP("hv::widgets::SkeletonStyle", "second run"),
     true},
}};

inline constexpr const SkeletonStyle& skeletonStyle(SkeletonRole role) {
  return kSkeletonStyles[static_cast<size_t>(role)];
}

}  // namespace hv::widgets
