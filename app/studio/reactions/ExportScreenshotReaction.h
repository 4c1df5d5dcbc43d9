// File › Export Screenshot…: the whole window or the 3D view as PNG.
#pragma once

#include <QImage>
#include <QObject>
#include <QString>

class QAction;

namespace hv::widgets {
class SceneView;
class StudioDocument;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class ExportScreenshotReaction : public QObject {
  Q_OBJECT

 public:
  enum class Capture { Window, Scene };
  ExportScreenshotReaction(QAction* action, widgets::SceneView* scene, const widgets::StudioDocument* document,
                           StatusReporter* reporter);
  // Writes `capture` to `path` (.png added when missing); false (having said why) when it cannot.
  bool save(QString path, Capture capture);
  QImage image(Capture capture) const;

 private:
  widgets::SceneView* scene_;
  const widgets::StudioDocument* document_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
