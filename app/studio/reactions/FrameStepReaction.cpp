// Stepping through frames.
#include "reactions/FrameStepReaction.h"

#include "hv/widgets/StudioDocument.h"
#include "reactions/RecordingRequired.h"

#include <QAction>

namespace hv::studio {

FrameStepReaction::FrameStepReaction(QAction* action, widgets::StudioDocument* document, int step) : QObject(action) {
  enableOnceARecordingIsOpen(action, document);
  connect(action, &QAction::triggered, this, [document, step] { document->goToFrame(document->frameIndex() + step); });
}

}  // namespace hv::studio
