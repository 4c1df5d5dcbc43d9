// View › Hide Points Outside the Crop: the scene's points outside the crop cube hidden rather than
// dimmed, remembered between sessions.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class SceneView;
}

namespace hv::studio {

class CropHighlightReaction : public QObject {
  Q_OBJECT

 public:
  CropHighlightReaction(QAction* action, widgets::SceneView* scene);
};

}  // namespace hv::studio
