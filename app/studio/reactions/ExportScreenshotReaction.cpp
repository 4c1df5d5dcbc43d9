// Screenshots of the window or the scene.
#include "reactions/ExportScreenshotReaction.h"

#include "StatusReporter.h"
#include "hv/widgets/SceneView.h"
#include "reactions/DialogFolder.h"

#include <QAction>
#include <QFileDialog>
#include <QInputDialog>
#include <QWidget>

namespace hv::studio {

ExportScreenshotReaction::ExportScreenshotReaction(QAction* action, widgets::SceneView* scene,
                                                   const widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(action), scene_(scene), document_(document), reporter_(reporter) {
  connect(action, &QAction::triggered, this, [this] {
    bool ok = false;
    const QStringList what = {tr("Whole window"), tr("3D view")};
    const QString choice =
        QInputDialog::getItem(reporter_->window(), tr("Export Screenshot"), tr("Capture:"), what, 0, false, &ok);
    if (!ok) return;
    const QString path = QFileDialog::getSaveFileName(reporter_->window(), tr("Export Screenshot"),
                                                      DialogFolder::start("screenshot", document_, "handview.png"),
                                                      tr("PNG images (*.png)"));
    DialogFolder::remember("screenshot", path);
    if (!path.isEmpty()) save(path, choice == what[0] ? Capture::Window : Capture::Scene);
  });
}

QImage ExportScreenshotReaction::image(Capture capture) const {
  return capture == Capture::Window ? reporter_->window()->grab().toImage() : scene_->grabImage();
}

bool ExportScreenshotReaction::save(QString path, Capture capture) {
  if (!path.endsWith(".png", Qt::CaseInsensitive)) path += ".png";
  const QImage shot = image(capture);
  if (shot.isNull() || !shot.save(path, "PNG")) {
    reporter_->error(tr("%1: cannot write the screenshot").arg(path));
    return false;
  }
  reporter_->status(
      tr("Saved the screenshot (%1 \u00d7 %2 pixels) to %3").arg(shot.width()).arg(shot.height()).arg(path));
  return true;
}

}  // namespace hv::studio
