// Showing and hiding the scene's skeletons.
#include "reactions/SkeletonVisibilityReaction.h"

#include <QAction>
#include <QSettings>

namespace hv::studio {

SkeletonVisibilityReaction::SkeletonVisibilityReaction(QAction* action, widgets::SceneView* scene,
                                                       widgets::SceneView::Skeleton skeleton, const QString& key)
    : QObject(action) {
  action->setObjectName("show_" + key);
  action->setCheckable(true);
  const QString setting = "scene/show_" + key;
  action->setChecked(QSettings().value(setting, true).toBool());
  scene->setSkeletonVisible(skeleton, action->isChecked());
  connect(action, &QAction::toggled, this, [scene, skeleton, setting](bool on) {
    scene->setSkeletonVisible(skeleton, on);
    QSettings().setValue(setting, on);
  });
}

}  // namespace hv::studio
