// The window's size, position and dock layout, restored at start and saved when it closes; layouts shown
// for a while (teaching mode, presenter mode) give the user's layout back when they end and are never
// saved as the user's.
#pragma once

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QSize>

#include <map>

class QDockWidget;
class QMainWindow;

namespace hv::studio {

class WindowStateBehavior : public QObject {
  Q_OBJECT

 public:
  // Restores the saved state now (the docks must exist); `firstSize` (at most the screen's free area)
  // when nothing was saved.
  WindowStateBehavior(QMainWindow* window, QSize firstSize);

  // Before a temporary layout changes the docks: returns the layout as it is now, which the closing
  // endTemporaryLayout() puts back (an empty one: the temporary layout gives the docks back itself).
  // The first of several nested ones keeps it as the user's, and the last of them to end, whichever it
  // is, puts the user's back instead of its own.
  QByteArray beginTemporaryLayout();
  // The docks the temporary layout that `owner` began puts aside while it lasts: hidden now, and kept
  // hidden when another temporary layout ends while this one lasts (teaching mode ending inside presenter
  // mode once brought the frame's details back onto the projector).
  void putAside(const QObject* owner, const QList<QDockWidget*>& docks);
  bool putAsideByAnother(const QObject* owner, const QDockWidget* dock) const;
  void endTemporaryLayout(const QObject* owner, const QByteArray& layout);
  bool inTemporaryLayout() const { return temporaries_ > 0; }
  bool restoredLayout() const { return restored_; }  // a saved layout was found at start
  // What would be saved now: the user's layout, also while a temporary one is shown.
  QByteArray userState() const;
  QByteArray userGeometry() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QMainWindow* window_;
  int temporaries_ = 0;
  std::map<const QObject*, QList<QPointer<QDockWidget>>> aside_;
  bool restored_ = false;
  QByteArray savedState_, savedGeometry_;
};

}  // namespace hv::studio
