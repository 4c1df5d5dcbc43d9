// Exporting corrected joints.
#include "reactions/ExportCorrectionsReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/DialogFolder.h"
#include "reactions/RecordingRequired.h"

#include <QAction>
#include <QFileDialog>

namespace hv::studio {

ExportCorrectionsReaction::ExportCorrectionsReaction(QAction* action, widgets::StudioDocument* document,
                                                     StatusReporter* reporter)
    : QObject(action), document_(document), reporter_(reporter) {
  enableOnceARecordingIsOpen(action, document_);
  connect(action, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(reporter_->window(), tr("Export Corrected Joints"),
                                                      DialogFolder::start("corrections", document_, "corrected.txt"),
                                                      tr("UVD text (*.txt);;HandView recording (folder)"));
    DialogFolder::remember("corrections", path);
    if (!path.isEmpty()) exportTo(path);
  });
}

bool ExportCorrectionsReaction::exportTo(const QString& path) {
  if (!document_->isOpen()) {
    reporter_->error(tr("Open a recording first."));
    return false;
  }
  const AnnotationSet& set = document_->annotations()->set();
  try {
    if (path.endsWith(".txt"))
      set.writeUvd(path.toStdString(), document_->recording()->intrinsics());
    else
      set.writeRecording(path.toStdString(), *document_->recording());
  } catch (const Error& e) {
    reporter_->error(QString::fromStdString(e.what()));
    return false;
  }
  reporter_->status(tr("Exported %1 corrected frame(s) to %2").arg(set.correctedFrames().size()).arg(path));
  return true;
}

}  // namespace hv::studio
