// Saving the annotation sidecar.
#include "reactions/SaveAnnotationsReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"

#include <QAction>

namespace hv::studio {

SaveAnnotationsReaction::SaveAnnotationsReaction(QAction* action, widgets::StudioDocument* document,
                                                 StatusReporter* reporter)
    : QObject(action), document_(document), reporter_(reporter) {
  connect(action, &QAction::triggered, this, &SaveAnnotationsReaction::save);
}

bool SaveAnnotationsReaction::save() {
  widgets::AnnotationDocument* annotations = document_->annotations();
  if (!annotations->isOpen()) {
    reporter_->error(tr("Open a recording first."));
    return false;
  }
  try {
    if (annotations->save() == widgets::AnnotationDocument::SaveResult::ChangedOnDisk) {
      const QString question =
          tr("%1 changed on disk since it was read. Overwrite it with these annotations?").arg(annotations->path());
      if (!reporter_->ask(question, false)) {
        reporter_->error(
            tr("%1 changed on disk: not overwritten. Your edits are kept (and autosaved).").arg(annotations->path()));
        return false;
      }
      annotations->save(true);
    }
  } catch (const Error& e) {
    reporter_->error(QString::fromStdString(e.what()));
    return false;
  }
  reporter_->status(tr("Saved annotations to %1").arg(annotations->path()));
  return true;
}

}  // namespace hv::studio
