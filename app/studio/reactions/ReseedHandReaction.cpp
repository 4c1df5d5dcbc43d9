// Re-seeding the hand with a click in the scene.
#include "reactions/ReseedHandReaction.h"

#include "StatusReporter.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/RecordingRequired.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <cmath>

namespace hv::studio {
namespace {
constexpr double kReachPx = 6;  // how far from a drawn point a click still means it
}

ReseedHandReaction::ReseedHandReaction(QAction* action, widgets::SceneView* scene, widgets::StudioDocument* document,
                                       StatusReporter* reporter)
    : QObject(action), action_(action), scene_(scene), document_(document), reporter_(reporter) {
  action_->setObjectName("reseedHand");
  action_->setCheckable(true);
  enableOnceARecordingIsOpen(action_, document_);
  connect(action_, &QAction::toggled, this, [this](bool on) {
    scene_->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
    if (on) reporter_->status(tr("Click the hand in the 3D view (Esc: cancel)"));
  });
  scene_->installEventFilter(this);
}

std::optional<QPoint> ReseedHandReaction::framePixelAt(const widgets::SceneView& scene, const DepthFrame& frame,
                                                       QPoint at) {
  vtkRenderer* renderer = scene.renderer();
  const int* size = renderer->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return std::nullopt;
  // The scene draws each measured pixel at its camera-space point (mm): project them as it does and take
  // the one under the pointer.
  vtkMatrix4x4* m =
      renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  double e[16];
  vtkMatrix4x4::DeepCopy(e, m);
  const double ratio = scene.devicePixelRatioF();
  const double clickX = at.x() * ratio, clickY = (scene.height() - at.y()) * ratio;  // VTK: y up
  const CameraIntrinsics& c = frame.intrinsics;
  std::optional<QPoint> best;
  double bestDepth = 2;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      const double d = frame.depthMm[static_cast<size_t>(v) * frame.width() + u];
      if (!(d > 0)) continue;
      const double x = (u - c.u0) / c.fx * d, y = (v - c.v0) / c.fy * d, z = d;
      const double w = e[12] * x + e[13] * y + e[14] * z + e[15];
      if (w <= 0) continue;
      const double nx = (e[0] * x + e[1] * y + e[2] * z + e[3]) / w, ny = (e[4] * x + e[5] * y + e[6] * z + e[7]) / w,
                   nz = (e[8] * x + e[9] * y + e[10] * z + e[11]) / w;
      const double px = (nx + 1) / 2 * size[0], py = (ny + 1) / 2 * size[1];
      if (std::hypot(px - clickX, py - clickY) > kReachPx * ratio || nz >= bestDepth) continue;
      bestDepth = nz;
      best = QPoint(u, v);
    }
  }
  return best;
}

bool ReseedHandReaction::eventFilter(QObject* watched, QEvent* event) {
  if (watched != scene_ || !action_->isChecked()) return QObject::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
      return static_cast<QMouseEvent*>(event)->buttons() != Qt::NoButton;  // no rotation meanwhile
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || !document_->isOpen()) return true;
      const std::optional<QPoint> pixel = framePixelAt(*scene_, document_->frame(), mouse->position().toPoint());
      if (!pixel) {
        reporter_->status(tr("No point there: click on the hand's points"));
        return true;
      }
      action_->setChecked(false);
      document_->reseedHand(pixel->x(), pixel->y());
      reporter_->status(tr("Frame %1 is centred on the hand where you clicked (pixel %2, %3); the frames after it "
                           "follow from there")
                            .arg(document_->frameIndex() + 1)
                            .arg(pixel->x())
                            .arg(pixel->y()));
      return true;
    }
    case QEvent::KeyPress:
      if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        action_->setChecked(false);
        return true;
      }
      break;
    default:
      break;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace hv::studio
