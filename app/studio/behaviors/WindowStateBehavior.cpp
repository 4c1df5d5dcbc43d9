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

QByteArray WindowStateBehavior::beginTemporaryLayout() {
  const QByteArray now = window_->saveState();
  if (temporaries_++ == 0) {
    savedState_ = now;
    savedGeometry_ = window_->saveGeometry();
  }
  return now;
}

void WindowStateBehavior::endTemporaryLayout(const QByteArray& layout) {
  if (temporaries_ == 0) return;
  --temporaries_;
  if (!layout.isEmpty()) window_->restoreState(layout);
  emit layoutRestored(layout);
}

QByteArray WindowStateBehavior::userState() const { return inTemporaryLayout() ? savedState_ : window_->saveState(); }

QByteArray WindowStateBehavior::userGeometry() const {
  return inTemporaryLayout() ? savedGeometry_ : window_->saveGeometry();
}

bool WindowStateBehavior::eventFilter(QObject* watched, QEvent* event) {
  // Filters installed later run first: a close that another behaviour refused never gets here.
  if (watched == window_ && event->type() == QEvent::Close) {
    QSettings settings;
    settings.setValue("window/geometry", userGeometry());
    settings.setValue("window/state", userState());
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace hv::studio
