// Teaching mode drives the 3D scene: each stage chosen on the pipeline strip moves the scene to what it
// explains, and the end of teaching mode gives the scene back as it was drawn before.
#pragma once

#include <QObject>

class QDockWidget;

namespace hv::widgets {
class PipelineStrip;
class SceneView;
}  // namespace hv::widgets

namespace hv::studio {

class TeachingSceneBehavior : public QObject {
  Q_OBJECT

 public:
  // `dock` holds the strip: hiding it ends teaching mode.
  TeachingSceneBehavior(widgets::PipelineStrip* strip, widgets::SceneView* scene, QDockWidget* dock);
};

}  // namespace hv::studio
