// Opening recordings.
#include "reactions/OpenRecordingReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/DialogFolder.h"
#include "reactions/RecentFilesReaction.h"

#include <QAction>
#include <QFileDialog>

namespace hv::studio {

OpenRecordingReaction::OpenRecordingReaction(QAction* action, widgets::StudioDocument* document,
                                             StatusReporter* reporter, Kind kind)
    : QObject(action) {
  connect(action, &QAction::triggered, this, [document, reporter, kind] {
    const QString start = DialogFolder::start("recording", document);
    const QString path = kind == Kind::Folder
                             ? QFileDialog::getExistingDirectory(reporter->window(), tr("Open Recording Folder"), start)
                             : QFileDialog::getOpenFileName(
                                   reporter->window(), tr("Open Recording File"), start,
                                   tr("Recordings and depth images (*.bag *.mkv *.png);;RealSense recordings (*.bag);;"
                                      "Azure Kinect recordings (*.mkv);;Depth images (*.png);;All files (*)"));
    DialogFolder::remember("recording", path);
    if (!path.isEmpty()) open(document, reporter, path);
  });
}

bool OpenRecordingReaction::open(widgets::StudioDocument* document, StatusReporter* reporter, const QString& path) {
  try {
    document->open(path);
  } catch (const Error& e) {
    reporter->error(QString::fromStdString(e.what()));
    return false;
  }
  RecentFilesReaction::remember(path);
  reporter->status(tr("Opened %1").arg(path));
  return true;
}

}  // namespace hv::studio
