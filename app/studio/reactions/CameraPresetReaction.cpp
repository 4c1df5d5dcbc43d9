// Camera presets of the scene.
#include "reactions/CameraPresetReaction.h"

#include "StatusReporter.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"

#include <QAction>

namespace hv::studio {

CameraPresetReaction::CameraPresetReaction(QAction* action, widgets::SceneView* scene,
                                           widgets::StudioDocument* document, StatusReporter* reporter, Preset preset)
    : QObject(action) {
  using Viewpoint = widgets::SceneView::Viewpoint;
  connect(action, &QAction::triggered, this, [=] {
    switch (preset) {
      case Preset::Reset:
        scene->resetCamera();
        break;
      case Preset::OriginalCamera:
        scene->lookThroughOriginalCamera();
        break;
      case Preset::Side:
        scene->showViewpoint(Viewpoint::Side);
        break;
      case Preset::Top:
        scene->showViewpoint(Viewpoint::Top);
        break;
      case Preset::PickedView:
        if (document->pickedView() >= 0)
          scene->lookThroughVirtualCamera(document->pickedView());
        else
          reporter->status(tr("Pick a view in the Virtual Views gallery first."));
        break;
    }
  });
}

}  // namespace hv::studio
