// The pipeline strip's stages shown in the scene.
#include "behaviors/TeachingSceneBehavior.h"

#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/SceneView.h"

#include <QDockWidget>

namespace hv::studio {

TeachingSceneBehavior::TeachingSceneBehavior(widgets::PipelineStrip* strip, widgets::SceneView* scene,
                                             QDockWidget* dock)
    : QObject(strip) {
  connect(strip, &widgets::PipelineStrip::stageChosen, scene, [scene, dock](int stage) {
    if (!dock->isHidden()) scene->showTeachingStage(stage);
  });
  connect(dock, &QDockWidget::visibilityChanged, scene, [scene, strip, dock](bool visible) {
    // Tabbed away is still teaching; only a hidden dock ends it.
    if (!visible && dock->isHidden())
      scene->showTeachingStage(-1);
    else if (visible && scene->teachingStage() < 0)
      scene->showTeachingStage(strip->stage());
  });
}

}  // namespace hv::studio
