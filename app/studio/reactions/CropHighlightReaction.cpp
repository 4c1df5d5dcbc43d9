// Hiding or dimming the points outside the crop cube.
#include "reactions/CropHighlightReaction.h"

#include "hv/widgets/SceneView.h"

#include <QAction>
#include <QSettings>

namespace hv::studio {

CropHighlightReaction::CropHighlightReaction(QAction* action, widgets::SceneView* scene) : QObject(action) {
  action->setObjectName("hideOutsideCrop");
  action->setCheckable(true);
  const QString setting = "scene/hideOutsideCrop";
  action->setChecked(QSettings().value(setting, false).toBool());
  scene->setHideOutsideCrop(action->isChecked());
  connect(action, &QAction::toggled, this, [scene, setting](bool on) {
    scene->setHideOutsideCrop(on);
    QSettings().setValue(setting, on);
  });
}

}  // namespace hv::studio
