// View › Rig Overview (r), Original Camera, Side, Top, Look Through Picked View: where the scene's camera
// goes, with a short flight there.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class SceneView;
class StudioDocument;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class CameraPresetReaction : public QObject {
  Q_OBJECT

 public:
  enum class Preset { Reset, OriginalCamera, PickedView, Side, Top };
  CameraPresetReaction(QAction* action, widgets::SceneView* scene, widgets::StudioDocument* document,
                       StatusReporter* reporter, Preset preset);
};

}  // namespace hv::studio
