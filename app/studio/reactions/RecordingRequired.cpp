// The shared enabled state of the actions on a recording.
#include "reactions/RecordingRequired.h"

#include "hv/widgets/StudioDocument.h"

#include <QAction>

namespace hv::studio {

void enableOnceARecordingIsOpen(QAction* action, const widgets::StudioDocument* document) {
  action->setEnabled(document->isOpen());
  QObject::connect(document, &widgets::StudioDocument::recordingOpened, action, [action] { action->setEnabled(true); });
}

}  // namespace hv::studio
