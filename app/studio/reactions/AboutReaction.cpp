// The About box.
#include "reactions/AboutReaction.h"

#include "hv/core/Version.h"

#include <vtkVersion.h>
#include <QAction>
#include <QMessageBox>
#include <QtGlobal>

namespace hv::studio {

AboutReaction::AboutReaction(QAction* action, QWidget* window) : QObject(action) {
  connect(action, &QAction::triggered, this,
          [window] { QMessageBox::about(window, tr("About HandView Studio"), versionsText()); });
}

QString AboutReaction::versionsText() {
  return tr("<h3>HandView Studio %1</h3>"
            "<p>3D hand pose from one depth image with virtual view selection "
            "(Cheng et al., AAAI 2022).</p>"
            "<p>Qt %2 \u00b7 VTK %3 \u00b7 LibTorch %4 \u00b7 CUDA kernels: %5</p>")
      .arg(QString::fromStdString(handViewVersion()), qVersion(), vtkVersion::GetVTKVersion(),
           QString::fromStdString(torchVersion()), builtWithCuda() ? tr("built") : tr("not built"));
}

}  // namespace hv::studio
