// Compares a picture of the studio with a committed baseline PNG, as F3D protects its renderings: a
// per-pixel tolerance that forgives anti-aliasing and a one-pixel shift, and a small share of pixels
// allowed to differ. HV_UPDATE_BASELINES=1 writes the baselines instead (look at every one before
// committing it); on a mismatch the picture and a difference image are kept beside the test for a look.
#pragma once

#include <QDir>
#include <QImage>
#include <QString>
#include <QtGlobal>
#include <algorithm>
#include <cstdlib>

namespace hv::test {

struct BaselineComparison {
  bool matches = false;
  double differingShare = 1.0;  // of the baseline's pixels
  QString message;
};

class ImageBaseline {
 public:
  // Pictures are compared at this width (height in proportion): small enough that the committed PNGs stay
  // lean, large enough that clipped text and a moved camera still show.
  static constexpr int kWidth = 800;
  // A pixel matches when one of the baseline's pixels in its 3x3 neighbourhood is within this many levels
  // in every channel.
  static constexpr int kChannelTolerance = 40;

  ImageBaseline(QString baselineDir, QString outputDir)
      : baselineDir_(std::move(baselineDir)), outputDir_(std::move(outputDir)) {}

  static bool updating() { return qEnvironmentVariableIntValue("HV_UPDATE_BASELINES") == 1; }

  // `allowedShare`: the share of pixels that may differ (text rendered a sub-pixel apart, a point cloud's
  // depth ties).
  BaselineComparison check(const QString& name, const QImage& picture, double allowedShare = 0.01) const {
    BaselineComparison result;
    const QImage actual = normalised(picture);
    const QString path = QDir(baselineDir_).filePath(name + ".png");
    if (updating()) {
      QDir().mkpath(baselineDir_);
      result.matches = actual.save(path, "PNG");
      result.differingShare = 0.0;
      result.message = result.matches ? QString("wrote %1").arg(path) : QString("%1: cannot write").arg(path);
      return result;
    }
    QImage expected(path);
    if (expected.isNull()) {
      result.message = QString("%1: no baseline (run with HV_UPDATE_BASELINES=1 and look at it)").arg(path);
      keep(name, actual, QImage());
      return result;
    }
    expected = expected.convertToFormat(QImage::Format_RGB32);
    if (expected.size() != actual.size()) {
      result.message = QString("%1: baseline is %2x%3, the picture %4x%5")
                           .arg(path)
                           .arg(expected.width())
                           .arg(expected.height())
                           .arg(actual.width())
                           .arg(actual.height());
      keep(name, actual, QImage());
      return result;
    }
    QImage difference(actual.size(), QImage::Format_RGB32);
    difference.fill(Qt::black);
    long differing = 0;
    for (int y = 0; y < actual.height(); ++y) {
      for (int x = 0; x < actual.width(); ++x) {
        if (!matchesNear(expected, x, y, actual.pixel(x, y))) {
          ++differing;
          difference.setPixel(x, y, qRgb(255, 0, 255));
        }
      }
    }
    result.differingShare = double(differing) / (double(actual.width()) * actual.height());
    result.matches = result.differingShare <= allowedShare;
    result.message = QString("%1: %2 % of the pixels differ (allowed %3 %)")
                         .arg(name)
                         .arg(100.0 * result.differingShare, 0, 'f', 2)
                         .arg(100.0 * allowedShare, 0, 'f', 2);
    if (!result.matches) {
      keep(name, actual, difference);
      result.message += QString("; the picture and the difference are in %1").arg(outputDir_);
    }
    return result;
  }

  static QImage normalised(const QImage& picture) {
    const QImage rgb = picture.convertToFormat(QImage::Format_RGB32);
    if (rgb.width() == kWidth) return rgb;
    return rgb.scaledToWidth(kWidth, Qt::SmoothTransformation);
  }

 private:
  static bool close(QRgb a, QRgb b) {
    return std::abs(qRed(a) - qRed(b)) <= kChannelTolerance && std::abs(qGreen(a) - qGreen(b)) <= kChannelTolerance &&
           std::abs(qBlue(a) - qBlue(b)) <= kChannelTolerance;
  }
  static bool matchesNear(const QImage& expected, int x, int y, QRgb pixel) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int ex = std::clamp(x + dx, 0, expected.width() - 1), ey = std::clamp(y + dy, 0, expected.height() - 1);
        if (close(expected.pixel(ex, ey), pixel)) return true;
      }
    }
    return false;
  }
  void keep(const QString& name, const QImage& actual, const QImage& difference) const {
    QDir().mkpath(outputDir_);
    actual.save(QDir(outputDir_).filePath(name + ".actual.png"), "PNG");
    if (!difference.isNull()) difference.save(QDir(outputDir_).filePath(name + ".difference.png"), "PNG");
  }

  QString baselineDir_, outputDir_;
};

}  // namespace hv::test
