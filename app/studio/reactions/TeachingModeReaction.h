// View › Teaching Mode (Ctrl+T): the pipeline strip under the scene, in a layout of its own that gives
// the user's layout back, untouched, when teaching mode ends. The frame's details, the metrics and the
// annotation tools wait meanwhile.
#pragma once

#include <QByteArray>
#include <QObject>

class QAction;
class QDockWidget;

namespace hv::studio {

class WindowStateBehavior;

class TeachingModeReaction : public QObject {
  Q_OBJECT

 public:
  // `action` becomes checkable; checking it shows `dock`, unchecking it (or closing the dock) ends the mode.
  TeachingModeReaction(QAction* action, QDockWidget* dock, WindowStateBehavior* windowState);

 private:
  void setOn(bool on);
  void showKeepingWindowSize();
  QAction* action_;
  QDockWidget* dock_;
  WindowStateBehavior* windowState_;
  bool on_ = false;
  QByteArray before_;
};

}  // namespace hv::studio
