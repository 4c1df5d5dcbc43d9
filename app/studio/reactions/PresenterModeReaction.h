// View › Presenter Mode (F11): for a projector, full screen with larger type, the scene, the gallery,
// the selection and the teaching strip laid out for the room; leaving it restores the window, its font
// and the user's layout as they were.
#pragma once

#include <QByteArray>
#include <QFont>
#include <QObject>

class QAction;
class QMainWindow;

namespace hv::studio {

class WindowStateBehavior;

class PresenterModeReaction : public QObject {
  Q_OBJECT

 public:
  PresenterModeReaction(QAction* action, QMainWindow* window, WindowStateBehavior* windowState);
  static constexpr double kFontScale = 1.6;

 private:
  void setOn(bool on);
  QMainWindow* window_;
  WindowStateBehavior* windowState_;
  bool on_ = false;
  QByteArray layout_, geometry_;
  Qt::WindowStates windowStates_;
  QFont font_;
};

}  // namespace hv::studio
