// View › Skeletons › …: whether the scene draws one of its skeletons, remembered between sessions.
#pragma once

#include "hv/widgets/SceneView.h"

#include <QObject>
#include <QString>

class QAction;

namespace hv::studio {

class SkeletonVisibilityReaction : public QObject {
  Q_OBJECT

 public:
  // `key` names the setting ("truth", "fused", ...) and the action (show_KEY).
  SkeletonVisibilityReaction(QAction* action, widgets::SceneView* scene, widgets::SceneView::Skeleton skeleton,
                             const QString& key);
};

}  // namespace hv::studio
