// The enabled state the actions that work on a recording share: off until the first recording opens.
#pragma once

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

// Disables `action` now and enables it once `document` has opened a recording (one stays open from then on).
void enableOnceARecordingIsOpen(QAction* action, const widgets::StudioDocument* document);

}  // namespace hv::studio
