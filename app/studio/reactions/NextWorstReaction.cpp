// Walking the frames from the worst down.
#include "reactions/NextWorstReaction.h"

#include "StatusReporter.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"

#include <QAction>

namespace hv::studio {

NextWorstReaction::NextWorstReaction(QAction* action, widgets::StudioDocument* document,
                                     widgets::TimelineWidget* timeline, StatusReporter* reporter)
    : QObject(action) {
  connect(action, &QAction::triggered, this, [=] {
    const int next = timeline->nextWorst(document->frameIndex());
    if (next >= 0)
      document->goToFrame(next);
    else
      reporter->status(tr("Analyse All first: the worst frames need every frame's error."));
  });
}

}  // namespace hv::studio
