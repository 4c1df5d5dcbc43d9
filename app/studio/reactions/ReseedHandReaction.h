// Analysis › Click the Hand: the next click on the hand in the 3D scene centres the current frame's crop
// there (when the locator missed it, or found the forearm), and the automatic locator follows the hand
// from that point into the frames after.
#pragma once

#include <QObject>
#include <QPoint>
#include <optional>

class QAction;

namespace hv {
struct DepthFrame;
}

namespace hv::widgets {
class SceneView;
class StudioDocument;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class ReseedHandReaction : public QObject {
  Q_OBJECT

 public:
  ReseedHandReaction(QAction* action, widgets::SceneView* scene, widgets::StudioDocument* document,
                     StatusReporter* reporter);
  // The pixel of `frame` whose point the scene draws nearest to widget position `at` (within a few
  // screen pixels, the one nearest the eye), or nothing where no point is drawn.
  static std::optional<QPoint> framePixelAt(const widgets::SceneView& scene, const DepthFrame& frame, QPoint at);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QAction* action_;
  widgets::SceneView* scene_;
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
