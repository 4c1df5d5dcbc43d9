// The scroll area of a panel that must be seen whole, asking for the panel's height.
#include "behaviors/WholePanelBehavior.h"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QScrollArea>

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

}  // namespace hv::studio
