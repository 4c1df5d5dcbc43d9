// Opening model bundles.
#include "reactions/OpenModelReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/DialogFolder.h"

#include <QAction>
#include <QFileDialog>

namespace hv::studio {

OpenModelReaction::OpenModelReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(action) {
  connect(action, &QAction::triggered, this, [document, reporter] {
    const QString path = QFileDialog::getExistingDirectory(reporter->window(), tr("Open Model Bundle"),
                                                           DialogFolder::start("model", document));
    DialogFolder::remember("model", path);
    if (!path.isEmpty()) open(document, reporter, path);
  });
}

bool OpenModelReaction::open(widgets::StudioDocument* document, StatusReporter* reporter, const QString& directory) {
  try {
    document->loadModel(directory);
  } catch (const Error& e) {
    reporter->error(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

}  // namespace hv::studio
