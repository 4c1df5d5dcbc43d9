// Opening what is dropped on the window.
#include "behaviors/DropToOpenBehavior.h"

#include "reactions/OpenModelReaction.h"
#include "reactions/OpenRecordingReaction.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QUrl>
#include <QWidget>

namespace hv::studio {

DropToOpenBehavior::DropToOpenBehavior(QWidget* window, widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(window), document_(document), reporter_(reporter) {
  window->setAcceptDrops(true);
  window->installEventFilter(this);
}

bool DropToOpenBehavior::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::DragEnter) {
    auto* enter = static_cast<QDragEnterEvent*>(event);
    const QList<QUrl> urls = enter->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile()) {
      enter->acceptProposedAction();
      return true;
    }
  } else if (event->type() == QEvent::Drop) {
    auto* drop = static_cast<QDropEvent*>(event);
    const QList<QUrl> urls = drop->mimeData()->urls();
    if (urls.isEmpty()) return false;
    const QString path = urls.first().toLocalFile();
    drop->acceptProposedAction();
    if (QFileInfo(path).isDir() && QFileInfo::exists(path + "/model.json"))
      OpenModelReaction::open(document_, reporter_, path);
    else
      OpenRecordingReaction::open(document_, reporter_, path);
    return true;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace hv::studio
