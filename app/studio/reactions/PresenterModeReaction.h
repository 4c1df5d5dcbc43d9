// View › Presenter Mode (F11): for a projector, full screen with larger type, the scene, the gallery,
// the selection, the metrics and the teaching strip laid out for the room; leaving it restores the
// window, its font and the docks as they were.
#pragma once

#include <QByteArray>
#include <QFont>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QRect>
#include <QSize>

class QAction;
class QDockWidget;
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
  QRect normalGeometry_;
  QList<QPointer<QDockWidget>> hidden_;
  Qt::WindowStates windowStates_;
  QFont font_;
};

}  // namespace hv::studio
