// A dock's share of the window.
#include "behaviors/DockShareBehavior.h"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QTimer>

#include <cmath>

namespace hv::studio {

DockShareBehavior::DockShareBehavior(QMainWindow* window, QDockWidget* dock, double firstShare)
    : QObject(dock), window_(window), dock_(dock), share_(firstShare) {
  window_->installEventFilter(this);
  dock_->installEventFilter(this);
}

bool DockShareBehavior::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::Resize) return QObject::eventFilter(watched, event);
  if (watched == window_ && window_->width() != windowWidth_) {
    following_ = true;
    QTimer::singleShot(0, this, &DockShareBehavior::follow);  // once the dock layout has the new width
  } else if (watched == dock_ && !following_ && windowWidth_ > 0 && window_->width() == windowWidth_ &&
             !dock_->isFloating() && dock_->isVisible()) {
    // Neither the window's resize nor one this behaviour asked for: the user's share (or a layout's).
    share_ = static_cast<double>(dock_->width()) / windowWidth_;
  }
  return QObject::eventFilter(watched, event);
}

void DockShareBehavior::follow() {
  const int width = window_->width();
  windowWidth_ = width;
  if (dock_->isVisible() && !dock_->isFloating()) {
    if (share_ <= 0) {
      share_ = static_cast<double>(dock_->width()) / width;  // the first layout's
    } else {
      const int wanted = static_cast<int>(std::lround(share_ * width));
      if (wanted != dock_->width()) window_->resizeDocks({dock_}, {wanted}, Qt::Horizontal);
    }
  }
  // What the dock layout does with it (now or in a posted layout request) is not the user's share.
  QTimer::singleShot(0, this, [this] { following_ = false; });
}

}  // namespace hv::studio
