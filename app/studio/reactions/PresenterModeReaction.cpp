// Presenter mode on and off.
#include "reactions/PresenterModeReaction.h"

#include "behaviors/WindowStateBehavior.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QEvent>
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
    // Where the window was, as the window itself knows it: restoreGeometry() places a window by its frame,
    // which it guesses (a title bar's height) where the window manager has not said, 20 px too low.
    normalGeometry_ = window_->normalGeometry();
    windowStates_ = window_->windowState();
    font_ = QApplication::font();
    QFont larger = font_;
    if (larger.pointSizeF() > 0)
      larger.setPointSizeF(larger.pointSizeF() * kFontScale);
    else
      larger.setPixelSize(qRound(larger.pixelSize() * kFontScale));
    QApplication::setFont(larger);
    // What a room reads: the scene, the views, what was chosen and how well it did; the frame's details
    // and the annotation tools wait on the desk. They are hidden and shown again by hand, for teaching
    // mode may outlast presenter mode: restoring a saved state with its strip shown crashed Qt 6.4 inside
    // QMainWindow::restoreState. Ending last, presenter mode has the user's layout put back whole.
    hidden_.clear();
    QList<QDockWidget*> aside;
    for (const char* name : {"frameDock", "annotationDock"}) {
      auto* dock = window_->findChild<QDockWidget*>(name);
      aside << dock;
      if (dock && !dock->isHidden()) hidden_ << dock;
    }
    windowState_->putAside(this, aside);
    window_->showFullScreen();
  } else {
    // The type first: the docks shown again then ask for the room of normal type, not of large. The
    // widgets hear of the application's font in posted events: they take it now.
    QApplication::setFont(font_);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::ApplicationFontChange);
    for (QDockWidget* dock : hidden_) {
      if (dock && !windowState_->putAsideByAnother(this, dock)) dock->show();
    }
    hidden_.clear();
    // The layouts take the normal type before the window is sized: with the large type's minimum still
    // in force it would come back taller than it was.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    window_->setWindowState(windowStates_);
    if (!(windowStates_ & (Qt::WindowMaximized | Qt::WindowFullScreen))) window_->setGeometry(normalGeometry_);
    windowState_->endTemporaryLayout(this, {});
  }
}

}  // namespace hv::studio
