// The unsaved-annotations guard.
#include "behaviors/UnsavedChangesBehavior.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/SaveAnnotationsReaction.h"

#include <QCloseEvent>
#include <QMainWindow>
#include <QMessageBox>
#include <cstdio>

namespace hv::studio {

UnsavedChangesBehavior::UnsavedChangesBehavior(QMainWindow* window, widgets::StudioDocument* document,
                                               SaveAnnotationsReaction* save, StatusReporter* reporter)
    : QObject(window), document_(document), save_(save), reporter_(reporter) {
  connect(document_->annotations(), &widgets::AnnotationDocument::modifiedChanged, window, &QWidget::setWindowModified);
  window->installEventFilter(this);
}

bool UnsavedChangesBehavior::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Close && !mayClose()) {
    event->ignore();
    return true;
  }
  return QObject::eventFilter(watched, event);
}

bool UnsavedChangesBehavior::mayClose() {
  widgets::AnnotationDocument* annotations = document_->annotations();
  if (!annotations->isModified()) return true;
  if (reporter_->batchMode()) {
    std::fprintf(stderr, "handview-studio: unsaved annotations kept in %s\n",
                 annotations->autosavePath().toLocal8Bit().constData());
    try {
      annotations->set().write(annotations->autosavePath().toStdString());
    } catch (const Error& e) {
      std::fprintf(stderr, "handview-studio: %s\n", e.what());
    }
    return true;
  }
  const auto answer =
      QMessageBox::question(reporter_->window(), tr("HandView Studio"), tr("Save the changed annotations?"),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !save_->save())) return false;
  if (answer == QMessageBox::Discard) annotations->discardRecovery();
  return true;
}

}  // namespace hv::studio
