// Looking through a virtual camera chosen by its index.
#include "reactions/LookThroughViewReaction.h"

#include "StatusReporter.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"

#include <QAction>
#include <QInputDialog>

namespace hv::studio {

LookThroughViewReaction::LookThroughViewReaction(QAction* action, widgets::SceneView* scene,
                                                 widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(action) {
  connect(action, &QAction::triggered, this, [=] {
    if (!document->currentAnalysis()) {
      reporter->status(tr("The frame has no virtual cameras until it is analysed."));
      return;
    }
    bool ok = false;
    // The picked view first: the one the user is most likely looking at in the gallery.
    const int start = document->pickedView() >= 0 ? document->pickedView() : VirtualCameraRig::kOriginalView;
    const int view = QInputDialog::getInt(scene->window(), tr("Look Through View"), tr("Virtual camera (0–24):"), start,
                                          0, VirtualCameraRig::kGridViews - 1, 1, &ok);
    if (ok) scene->lookThroughVirtualCamera(view);
  });
}

}  // namespace hv::studio
