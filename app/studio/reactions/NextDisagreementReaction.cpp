// Walking the frames where two runs disagree most.
#include "reactions/NextDisagreementReaction.h"

#include "StatusReporter.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"

#include <QAction>

namespace hv::studio {

NextDisagreementReaction::NextDisagreementReaction(QAction* action, widgets::StudioDocument* document,
                                                   widgets::TimelineWidget* timeline, StatusReporter* reporter)
    : QObject(action) {
  setObjectName("nextDisagreement");
  action->setEnabled(document->hasSecondRun());
  connect(document, &widgets::StudioDocument::secondRunChanged, action,
          [action, document] { action->setEnabled(document->hasSecondRun()); });
  connect(action, &QAction::triggered, this, [=] {
    const int next = timeline->nextBiggestDisagreement(document->frameIndex());
    if (next >= 0)
      document->goToFrame(next);
    else
      reporter->status(tr("Open a second run (File \u203a Compare with Run\u2026) with frames in common first."));
  });
}

}  // namespace hv::studio
