// Stepping through frames.
#include "reactions/FrameStepReaction.h"

#include "hv/widgets/StudioDocument.h"

#include <QAction>

namespace hv::studio {

FrameStepReaction::FrameStepReaction(QAction* action, widgets::StudioDocument* document, int step) : QObject(action) {
  action->setEnabled(false);
  connect(document, &widgets::StudioDocument::recordingOpened, action, [action] { action->setEnabled(true); });
  connect(action, &QAction::triggered, this, [document, step] { document->goToFrame(document->frameIndex() + step); });
}

}  // namespace hv::studio
