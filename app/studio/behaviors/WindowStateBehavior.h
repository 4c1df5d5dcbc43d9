// The window's size, position and dock layout, restored at start and saved when it closes.
#pragma once

#include <QObject>
#include <QSize>

class QMainWindow;

namespace hv::studio {

class WindowStateBehavior : public QObject {
  Q_OBJECT

 public:
  // Restores the saved state now (the docks must exist); `firstSize` when nothing was saved.
  WindowStateBehavior(QMainWindow* window, QSize firstSize);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QMainWindow* window_;
};

}  // namespace hv::studio
