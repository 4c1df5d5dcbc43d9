// Presenter mode on and off.
#include "reactions/PresenterModeReaction.h"

#include "behaviors/WindowStateBehavior.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMainWindow>

namespace hv::studio {

PresenterModeReaction::PresenterModeReaction(QAction* action, QMainWindow* window, WindowStateBehavior* windowState)
    : QObject(action), window_(window), windowState_(windowState) {
  action->setCheckable(true);
  connect(action, &QAction::toggled, this, &PresenterModeReaction::setOn);
}

void PresenterModeReaction::setOn(bool on) {
  if (on == on_) return;
  on_ = on;
  if (on) {
    windowState_->beginTemporaryLayout();
    geometry_ = window_->saveGeometry();
    windowStates_ = window_->windowState();
    font_ = QApplication::font();
    QFont larger = font_;
    if (larger.pointSizeF() > 0)
      larger.setPointSizeF(larger.pointSizeF() * kFontScale);
    else
      larger.setPixelSize(qRound(larger.pixelSize() * kFontScale));
    QApplication::setFont(larger);
    // What a room reads: the scene, the views, what was chosen and how well it did; the frame's details
    // and the annotation tools wait on the desk. They are hidden and shown again by hand: restoring a
    // saved state here crashed Qt 6.4 inside QMainWindow::restoreState.
    hidden_.clear();
    for (const char* name : {"frameDock", "annotationDock"}) {
      auto* dock = window_->findChild<QDockWidget*>(name);
      if (dock && !dock->isHidden()) {
        hidden_ << dock;
        dock->hide();
      }
    }
    window_->showFullScreen();
  } else {
    for (QDockWidget* dock : hidden_) {
      if (dock) dock->show();
    }
    hidden_.clear();
    QApplication::setFont(font_);
    window_->setWindowState(windowStates_);
    window_->restoreGeometry(geometry_);
    windowState_->endTemporaryLayout({});
  }
}

}  // namespace hv::studio
