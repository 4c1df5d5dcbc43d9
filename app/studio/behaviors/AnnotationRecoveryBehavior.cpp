// Offering unsaved annotations back.
#include "behaviors/AnnotationRecoveryBehavior.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"

namespace hv::studio {

AnnotationRecoveryBehavior::AnnotationRecoveryBehavior(widgets::StudioDocument* document, StatusReporter* reporter,
                                                       QObject* parent)
    : QObject(parent), document_(document), reporter_(reporter) {
  // Asked once the first frame is out (the docks, connected before, have taken it), so that the question
  // comes over the recording it is about.
  connect(document_, &widgets::StudioDocument::recordingOpened, this, [this] { opened_ = true; });
  connect(document_, &widgets::StudioDocument::frameChanged, this, [this] {
    if (!opened_) return;
    opened_ = false;
    offerRecovery();
  });
}

void AnnotationRecoveryBehavior::offerRecovery() {
  widgets::AnnotationDocument* annotations = document_->annotations();
  if (!annotations->relocation().isEmpty()) reporter_->status(annotations->relocation());
  if (!annotations->recoveryAvailable()) return;
  const bool recover = reporter_->ask(
      tr("Annotations of this recording were not saved when the studio last closed. Recover them?"), true);
  try {
    if (recover)
      annotations->recover();
    else
      annotations->discardRecovery();
  } catch (const Error& e) {
    reporter_->error(QString::fromStdString(e.what()));
    return;
  }
  if (recover)
    reporter_->status(tr("Recovered unsaved annotations from %1 (not saved yet)").arg(annotations->autosavePath()));
}

}  // namespace hv::studio
