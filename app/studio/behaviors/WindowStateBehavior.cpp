// Saving and restoring the window layout.
#include "behaviors/WindowStateBehavior.h"

#include <QEvent>
#include <QMainWindow>
#include <QSettings>

namespace hv::studio {

WindowStateBehavior::WindowStateBehavior(QMainWindow* window, QSize firstSize) : QObject(window), window_(window) {
  QSettings settings;
  if (!window_->restoreGeometry(settings.value("window/geometry").toByteArray())) window_->resize(firstSize);
  window_->restoreState(settings.value("window/state").toByteArray());
  window_->installEventFilter(this);
}

bool WindowStateBehavior::eventFilter(QObject* watched, QEvent* event) {
  // Filters installed later run first: a close that another behaviour refused never gets here.
  if (watched == window_ && event->type() == QEvent::Close) {
    QSettings settings;
    settings.setValue("window/geometry", window_->saveGeometry());
    settings.setValue("window/state", window_->saveState());
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace hv::studio
