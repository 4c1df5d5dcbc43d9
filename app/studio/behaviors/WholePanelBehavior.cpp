// The scroll area of a panel that must be seen whole, asking for the panel's height.
#include "behaviors/WholePanelBehavior.h"

#include <QDockWidget>
#include <QEvent>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScrollArea>
#include <QTimer>

namespace hv::studio {

WholePanelBehavior::WholePanelBehavior(QScrollArea* scroll, std::function<int(int)> height)
    : QObject(scroll), scroll_(scroll), height_(std::move(height)) {
  scroll_->installEventFilter(this);
  // A panel with a layout asks itself for a new layout; a plain widget (a label) asks its parent, the viewport.
  viewport_ = scroll_->viewport();
  viewport_->installEventFilter(this);
  panel_ = scroll_->widget();
  if (panel_) panel_->installEventFilter(this);
  fit();
}

bool WholePanelBehavior::eventFilter(QObject* watched, QEvent* event) {
  // A new size rewraps the text, or leaves a part less room than it needs (the column's other docks
  // changed); new text (a frame's result) may take more lines; so may a new font (presenter mode).
  const QEvent::Type type = event->type();
  // Only pointers are compared: the children's events still come while the scroll area is destroyed.
  const bool panel = panel_ && watched == panel_;
  // The viewport alone changes size where the scroll area ends it at a whole line (PanelScrollArea).
  if ((watched == scroll_ && (type == QEvent::Resize || type == QEvent::Show)) ||
      (watched == viewport_ && type == QEvent::Resize) || (panel && type == QEvent::FontChange) ||
      ((panel || watched == viewport_) && type == QEvent::LayoutRequest)) {
    fit();
  }
  return QObject::eventFilter(watched, event);
}

void WholePanelBehavior::fit() {
  QWidget* panel = panel_;
  if (!panel) return;
  // The width without a vertical scroll bar: with the whole panel in view there is none.
  const int width = scroll_->contentsRect().width();
  if (height_) return fitPart(width);
  int height = panel->hasHeightForWidth() ? panel->heightForWidth(width) : -1;
  if (height < 0) height = panel->sizeHint().height();
  height += scroll_->height() - scroll_->contentsRect().height();
  if (height != scroll_->minimumHeight()) scroll_->setMinimumHeight(height);
  // Where it fits without a scroll bar it has none: QScrollArea decides at the width it has, and a bar
  // shown for a moment (while the docks settle) narrows the panel until it needs the bar, and keeps it.
  const Qt::ScrollBarPolicy bar = scroll_->height() >= height ? Qt::ScrollBarAlwaysOff : Qt::ScrollBarAsNeeded;
  if (scroll_->verticalScrollBarPolicy() != bar) scroll_->setVerticalScrollBarPolicy(bar);
  // Once the dock layout has finished what resized it (a resize asked for in the middle of its layout
  // is undone by the rest of it: a window made larger kept the blank room).
  if (!spareQueued_) {
    spareQueued_ = true;
    QTimer::singleShot(0, this, [this] {
      spareQueued_ = false;
      giveUpSpareRoom(scroll_->minimumHeight());  // the panel's height, as fit() last measured it
    });
  }
  // Nor is it cut at the side, where it never scrolls: its controls' width (presenter mode's larger type
  // widens them) is the dock's least.
  const int least = panel->minimumSizeHint().width() + scroll_->width() - scroll_->contentsRect().width();
  if (least != scroll_->minimumWidth()) scroll_->setMinimumWidth(least);
}

void WholePanelBehavior::fitPart(int width) {
  // Asked of the dock layout rather than made its minimum: the window never grows for it (a hidden
  // dock's stale width would), and where the other docks are at their own minimum the part scrolls.
  // Like a minimum, it holds against dragging the dock's edge while the column has the room.
  auto* dock = qobject_cast<QDockWidget*>(scroll_->parentWidget());
  auto* window = dock ? qobject_cast<QMainWindow*>(dock->parentWidget()) : nullptr;
  if (!window || !scroll_->isVisible() || dock->isFloating() || resizing_) return;
  const int missing = height_(width) - viewport_->height();
  if (missing <= 0) return;
  resizing_ = true;
  window->resizeDocks({dock}, {dock->height() + missing}, Qt::Vertical);
  resizing_ = false;
}

void WholePanelBehavior::giveUpSpareRoom(int panelHeight) {
  // Not while a separator is dragged: the user's hand decides there (what they leave is kept until the
  // window or the panel changes).
  auto* dock = qobject_cast<QDockWidget*>(scroll_->parentWidget());
  auto* window = dock ? qobject_cast<QMainWindow*>(dock->parentWidget()) : nullptr;
  if (!window || !scroll_->isVisible() || dock->isFloating() || resizing_ ||
      QGuiApplication::mouseButtons() != Qt::NoButton)
    return;
  const int spare = scroll_->height() - panelHeight;
  if (spare <= 0) return;
  // The docks of its column (the current tab of a tabbed group) and the one right below it.
  const QRect at = dock->geometry();
  QList<QDockWidget*> column;
  QDockWidget* below = nullptr;
  for (QDockWidget* d : window->findChildren<QDockWidget*>()) {
    const QRect g = d->geometry();
    if (!d->isVisible() || d->isFloating() || window->dockWidgetArea(d) != window->dockWidgetArea(dock) ||
        g.left() >= at.right() || g.right() <= at.left())
      continue;
    column << d;
    if (g.top() > at.bottom() && (!below || g.top() < below->geometry().top())) below = d;
  }
  if (!below) return;
  // The others keep their heights, so the spare room can go to the one below alone (its tab bar, where
  // it has one, is not in its height: it is not resized itself).
  QList<int> heights;
  column.removeOne(below);
  for (QDockWidget* d : column) heights << (d == dock ? d->height() - spare : d->height());
  resizing_ = true;
  window->resizeDocks(column, heights, Qt::Vertical);
  resizing_ = false;
}

}  // namespace hv::studio
