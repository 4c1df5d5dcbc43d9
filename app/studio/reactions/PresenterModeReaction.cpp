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
    layout_ = windowState_->beginTemporaryLayout();
    geometry_ = window_->saveGeometry();
    windowStates_ = window_->windowState();
    font_ = QApplication::font();
    QFont larger = font_;
    if (larger.pointSizeF() > 0)
      larger.setPointSizeF(larger.pointSizeF() * kFontScale);
    else
      larger.setPixelSize(qRound(larger.pixelSize() * kFontScale));
    QApplication::setFont(larger);
    // What a room reads: the scene, the views and what was chosen; the frame's details, the metrics and
    // the annotation tools wait on the desk.
    for (const char* name : {"frameDock", "metricsDock", "annotationDock"}) {
      if (auto* dock = window_->findChild<QDockWidget*>(name)) dock->hide();
    }
    window_->showFullScreen();
  } else {
    QApplication::setFont(font_);
    window_->setWindowState(windowStates_);
    window_->restoreGeometry(geometry_);
    windowState_->endTemporaryLayout(layout_);
  }
}

}  // namespace hv::studio
