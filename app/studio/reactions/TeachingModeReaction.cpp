// Teaching mode on and off.
#include "reactions/TeachingModeReaction.h"

#include "behaviors/WindowStateBehavior.h"

#include <QAction>
#include <QDockWidget>
#include <QLayout>
#include <QMainWindow>

namespace hv::studio {

TeachingModeReaction::TeachingModeReaction(QAction* action, QDockWidget* dock, WindowStateBehavior* windowState)
    : QObject(action), action_(action), dock_(dock), windowState_(windowState) {
  action_->setCheckable(true);
  connect(action_, &QAction::toggled, this, &TeachingModeReaction::setOn);
  // The dock's own close button ends the mode as the action does.
  connect(dock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (!visible && on_ && dock_->isHidden()) action_->setChecked(false);
  });
  dock_->hide();  // a layout saved by an older studio with the strip open is the user's without it
}

void TeachingModeReaction::showKeepingWindowSize() {
  // A main window grows to give a dock that appears its preferred height, past the screen's edge on a
  // small one (and past the size --screenshot asked for): the strip takes its room from the others instead.
  QWidget* window = dock_->window();
  const QSize size = window->size();
  dock_->show();
  dock_->raise();
  if (window->layout()) window->layout()->activate();
  if (!(window->windowState() & (Qt::WindowMaximized | Qt::WindowFullScreen)) && window->size() != size)
    window->resize(size.expandedTo(window->minimumSizeHint()));
}

void TeachingModeReaction::setOn(bool on) {
  if (on == on_) return;
  on_ = on;
  if (on) {
    before_ = windowState_->beginTemporaryLayout();  // before the strip takes its height from the other docks
    // The method's stages are taught on the scene, the views and the selection; the frame's details, the
    // metrics and the annotation tools wait (as in presenter mode). On a 640-pixel screen the strip, read
    // to the room, takes their room, not the selection's, which must be seen whole.
    QList<QDockWidget*> aside;
    for (const char* name : {"frameDock", "metricsDock", "annotationDock"})
      aside << dock_->window()->findChild<QDockWidget*>(name);
    windowState_->putAside(this, aside);
    showKeepingWindowSize();
  } else {
    dock_->hide();
    windowState_->endTemporaryLayout(this, before_);
  }
}

}  // namespace hv::studio
