// Shared set-up of the widget tests: a tiny random model, small recordings with ground truth written to a
// temporary folder, a document that has one open, and the pixel helpers the tests look at the widgets with.
#pragma once

#include "hv/core/ModelBundle.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/StudioDocument.h"

#include <QColor>
#include <QFile>
#include <QImage>
#include <QSet>
#include <QSettings>
#include <QString>
#include <QTemporaryDir>
#include <QTest>
#include <cstdlib>

namespace hv::widgets::test {

// Settings (the selection panel remembers its options) go to the test's folder: runs stay independent of
// each other and of the user's studio.
inline void isolateSettings(const QTemporaryDir& dir) {
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.filePath("settings"));
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.filePath("settings"));
  QSettings().clear();
}

// A random model with the tiny backbone, saved once under `dir`: an analysis takes a fraction of a second
// on the CPU, and the widgets need analyses, not accurate ones.
inline QString tinyModel(const QTemporaryDir& dir) {
  const QString path = dir.filePath("tiny-model");
  if (!QFile::exists(path + "/model.json")) {
    ModelBundleInfo info;
    info.name = "widget-test-tiny";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    ModelBundle::createRandom(info, 4)->save(path.toStdString());
  }
  return path;
}

// `frames` frames of the procedural hand (with ground truth) written as a recording under `dir`, so that
// the annotation sidecar and its autosave land in the temporary folder, never beside the sources.
inline QString synthRecording(const QTemporaryDir& dir, const QString& name, int frames, int seed = 7) {
  const QString path = dir.filePath(name);
  if (!QFile::exists(path)) {
    const auto source = openRecording(QString("synth:%1:%2").arg(seed).arg(frames).toStdString());
    HandViewRecording::write(path.toStdString(), name.toStdString(), frames, [&](int i) { return source->frame(i); });
  }
  return path;
}

// The tiny model loaded and `recording` open; the first frame's analysis may still be running.
inline bool openOnTinyModel(StudioDocument& document, const QTemporaryDir& dir, const QString& recording) {
  document.loadModel(tinyModel(dir));
  document.open(recording);
  return document.isOpen() && document.bundle().info().name == "widget-test-tiny";
}

inline bool waitForAnalysis(const StudioDocument& document, int frame, int timeoutMs = 60000) {
  return QTest::qWaitFor([&] { return document.analysis(frame) != nullptr; }, timeoutMs);
}

inline bool near(const QColor& c, const QColor& expected, int tolerance = 12) {
  return std::abs(c.red() - expected.red()) <= tolerance && std::abs(c.green() - expected.green()) <= tolerance &&
         std::abs(c.blue() - expected.blue()) <= tolerance;
}

// Pixels of `colour` inside `region` (the whole image when empty), each channel within `tolerance`
// (antialiased thin lines never cover a pixel whole).
inline int countColour(const QImage& image, const QColor& colour, QRect region = {}, int tolerance = 0) {
  if (region.isEmpty()) region = image.rect();
  region &= image.rect();
  int n = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    for (int x = region.left(); x <= region.right(); ++x) {
      const QRgb p = image.pixel(x, y);
      n += std::abs(qRed(p) - colour.red()) <= tolerance && std::abs(qGreen(p) - colour.green()) <= tolerance &&
           std::abs(qBlue(p) - colour.blue()) <= tolerance;
    }
  }
  return n;
}

inline int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  }
  return colours.size();
}

}  // namespace hv::widgets::test
