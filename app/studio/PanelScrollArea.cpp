// A dock's scrolled panel whose view ends at a whole line.
#include "PanelScrollArea.h"

#include <QEvent>

namespace hv::studio {

PanelScrollArea::PanelScrollArea(QWidget* panel, QWidget* parent) : QScrollArea(parent) {
  setWidgetResizable(true);
  setFrameShape(QFrame::NoFrame);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // text wraps to the dock's width instead
  setWidget(panel);
  // Two lines of text at least, not the scroll bar's own minimum: docks share small screens' height.
  setMinimumHeight(2 * fontMetrics().height() + 4);
}

void PanelScrollArea::setWholeLines(std::function<int(int, int)> wholeLines) {
  wholeLines_ = std::move(wholeLines);
  endAtWholeLine();
}

void PanelScrollArea::resizeEvent(QResizeEvent* event) {
  QScrollArea::resizeEvent(event);
  endAtWholeLine();
}

bool PanelScrollArea::eventFilter(QObject* watched, QEvent* event) {
  const bool result = QScrollArea::eventFilter(watched, event);
  // New text (a frame's result, another language), a new width or new type (presenter mode's, given to
  // a hidden dock too, whose panel keeps its size) moves the panel's line ends.
  const QEvent::Type type = event->type();
  if (watched == widget() && (type == QEvent::Resize || type == QEvent::FontChange || type == QEvent::LayoutRequest))
    endAtWholeLine();
  return result;
}

void PanelScrollArea::endAtWholeLine() {
  if (!wholeLines_) return;
  // The height there would be without the blank strip; the width is the viewport's (beside any scroll bar).
  const int full = viewport()->height() + cut_;
  const int cut = full - wholeLines_(viewport()->width(), full);
  if (cut == cut_ || cut < 0) return;
  cut_ = cut;
  setViewportMargins(0, 0, 0, cut_);
}

}  // namespace hv::studio
