// View › Reset Camera, Original Camera, Look Through Picked View: where the scene's camera goes.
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
  enum class Preset { Reset, OriginalCamera, PickedView };
  CameraPresetReaction(QAction* action, widgets::SceneView* scene, widgets::StudioDocument* document,
                       StatusReporter* reporter, Preset preset);
};

}  // namespace hv::studio
