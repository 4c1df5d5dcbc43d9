// The window's size, position and dock layout, restored at start and saved when it closes; layouts shown
// for a while (teaching mode, presenter mode) give the user's layout back when they end and are never
// saved as the user's.
#pragma once

#include <QByteArray>
#include <QObject>
#include <QSize>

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
  void endTemporaryLayout(const QByteArray& layout);
  bool inTemporaryLayout() const { return temporaries_ > 0; }
  bool restoredLayout() const { return restored_; }  // a saved layout was found at start
  // What would be saved now: the user's layout, also while a temporary one is shown.
  QByteArray userState() const;
  QByteArray userGeometry() const;

 signals:
  // After endTemporaryLayout() put `layout` back (empty: the temporary layout gave back the docks itself;
  // the user's layout when the last one ended).
  void layoutRestored(const QByteArray& layout);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QMainWindow* window_;
  int temporaries_ = 0;
  bool restored_ = false;
  QByteArray savedState_, savedGeometry_;
};

}  // namespace hv::studio
