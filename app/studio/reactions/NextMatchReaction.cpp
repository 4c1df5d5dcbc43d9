// Going to the next marked frame.
#include "reactions/NextMatchReaction.h"

#include "StatusReporter.h"
#include "hv/widgets/FrameFilterBox.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"

#include <QAction>

namespace hv::studio {

NextMatchReaction::NextMatchReaction(QAction* action, widgets::StudioDocument* document,
                                     widgets::TimelineWidget* timeline, widgets::FrameFilterBox* filter,
                                     StatusReporter* reporter)
    : QObject(action) {
  connect(action, &QAction::triggered, this, [=] {
    const int next = timeline->nextMarked(document->frameIndex());
    if (next >= 0)
      document->goToFrame(next);
    else
      reporter->status(tr("No frame matches \u201c%1\u201d.").arg(filter->currentText()));
  });
}

}  // namespace hv::studio
