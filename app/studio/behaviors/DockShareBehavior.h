// A dock that keeps its share of the window's width as the window's width changes, the share it was
// last given (a drag of its edge, a restored layout, the first layout): on a 2560-pixel screen the
// virtual views get pictures twice as large, not a scene with the room of two.
#pragma once

#include <QObject>

class QDockWidget;
class QMainWindow;

namespace hv::studio {

class DockShareBehavior : public QObject {
  Q_OBJECT

 public:
  // `firstShare`: the share of a first layout (no saved one), whatever width the window starts at; 0
  // takes the first layout's own.
  DockShareBehavior(QMainWindow* window, QDockWidget* dock, double firstShare = 0);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void follow();  // the window's new width: the dock's share of it
  QMainWindow* window_;
  QDockWidget* dock_;
  double share_ = 0;        // of the window's width; 0 until the first layout
  int windowWidth_ = 0;     // the width follow() last saw
  bool following_ = false;  // the dock layout gives out the window's new width or what follow() asked
};

}  // namespace hv::studio
