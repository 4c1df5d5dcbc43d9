// View › Next Frame / Previous Frame (PgDn / PgUp).
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class FrameStepReaction : public QObject {
  Q_OBJECT

 public:
  FrameStepReaction(QAction* action, widgets::StudioDocument* document, int step);
};

}  // namespace hv::studio
