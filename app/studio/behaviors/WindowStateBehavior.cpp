// Saving and restoring the window layout.
#include "behaviors/WindowStateBehavior.h"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QScreen>
#include <QSettings>

namespace hv::studio {

WindowStateBehavior::WindowStateBehavior(QMainWindow* window, QSize firstSize) : QObject(window), window_(window) {
  QSettings settings;
  if (!window_->restoreGeometry(settings.value("window/geometry").toByteArray())) {
    const QScreen* screen = window_->screen();
    window_->resize(screen ? firstSize.boundedTo(screen->availableGeometry().size()) : firstSize);
  }
  restored_ = window_->restoreState(settings.value("window/state").toByteArray());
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

void WindowStateBehavior::putAside(const QObject* owner, const QList<QDockWidget*>& docks) {
  QList<QPointer<QDockWidget>>& mine = aside_[owner];
  for (QDockWidget* dock : docks) {
    if (!dock) continue;
    mine << dock;
    dock->hide();
  }
}

bool WindowStateBehavior::putAsideByAnother(const QObject* owner, const QDockWidget* dock) const {
  for (const auto& [other, docks] : aside_) {
    if (other != owner && docks.contains(dock)) return true;
  }
  return false;
}

void WindowStateBehavior::endTemporaryLayout(const QObject* owner, const QByteArray& layout) {
  aside_.erase(owner);
  if (temporaries_ == 0) return;
  // The last to end gives back the user's layout, whichever began first: a layout that one of them saved
  // was laid out for the other (presenter mode's larger type, a dock it hid), and giving the docks back by
  // hand leaves them at the sizes that the larger type asked for.
  const QByteArray back = --temporaries_ == 0 ? savedState_ : layout;
  if (!back.isEmpty()) window_->restoreState(back);
  for (const auto& [other, docks] : aside_) {
    for (QDockWidget* dock : docks) {
      if (dock) dock->hide();
    }
  }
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
