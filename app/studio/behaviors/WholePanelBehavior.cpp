// The scroll area of a panel that must be seen whole, asking for the panel's height.
#include "behaviors/WholePanelBehavior.h"

#include <QEvent>
#include <QScrollArea>
#include <QTimer>

namespace hv::studio {

WholePanelBehavior::WholePanelBehavior(QScrollArea* scroll) : QObject(scroll), scroll_(scroll) {
  scroll_->installEventFilter(this);
  if (scroll_->widget()) scroll_->widget()->installEventFilter(this);
  fit();
}

bool WholePanelBehavior::eventFilter(QObject* watched, QEvent* event) {
  // A new width rewraps the text; new text (a frame's result) may take more lines.
  if ((watched == scroll_ && event->type() == QEvent::Resize) ||
      (watched == scroll_->widget() && event->type() == QEvent::LayoutRequest)) {
    fit();
  }
  return QObject::eventFilter(watched, event);
}

void WholePanelBehavior::fit() {
  QWidget* panel = scroll_->widget();
  if (!panel) return;
  // The width without a vertical scroll bar: with the whole panel in view there is none.
  const int width = scroll_->contentsRect().width();
  int height = panel->hasHeightForWidth() ? panel->heightForWidth(width) : -1;
  if (height < 0) height = panel->sizeHint().height();
  height += scroll_->height() - scroll_->contentsRect().height();
  if (height != scroll_->minimumHeight()) scroll_->setMinimumHeight(height);
}

}  // namespace hv::studio
