// Opening results computed elsewhere, as the analyses or as a second run.
#include "reactions/OpenResultsReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/RecordingRequired.h"

#include <QAction>
#include <QFileDialog>

namespace hv::studio {

OpenResultsReaction::OpenResultsReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter,
                                         Kind kind)
    : QObject(action), document_(document), reporter_(reporter), kind_(kind) {
  setObjectName(kind == Kind::Results ? "openResults" : "openSecondRun");
  enableOnceARecordingIsOpen(action, document_);
  connect(action, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        reporter_->window(), kind_ == Kind::Results ? tr("Open Results") : tr("Compare with Run"), QString(),
        tr("HandView results (*.h5 *.json);;All files (*)"));
    if (!path.isEmpty()) open(path);
  });
}

bool OpenResultsReaction::open(const QString& path) {
  try {
    if (kind_ == Kind::Results) {
      document_->openResults(path);
      reporter_->status(
          tr("%1 frames known; numbers from %2").arg(document_->store().keptCount()).arg(document_->analysisSource()));
    } else {
      document_->openSecondRun(path);
      reporter_->status(
          tr("Comparing with %1: the timeline shows how far the runs are apart").arg(document_->secondRunSource()));
    }
    return true;
  } catch (const Error& e) {
    reporter_->error(QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace hv::studio
