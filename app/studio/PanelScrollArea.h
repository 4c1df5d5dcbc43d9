// A dock's panel that scrolls when the dock is shorter than the panel: its text is never squashed, and
// given where the panel's lines end, the part in view ends at a whole line, never half of one (the
// rest of the dock stays blank until the next line fits). The dock's size is left to the user and the
// dock layout: only the viewport is shortened, so dragging the dock's edge moves it pixel by pixel.
#pragma once

#include <QScrollArea>

#include <functional>

namespace hv::studio {

class PanelScrollArea : public QScrollArea {
  Q_OBJECT

 public:
  PanelScrollArea(QWidget* panel, QWidget* parent);
  // `wholeLines(width, atMost)`: the tallest height of at most `atMost` pixels at which one of the
  // panel's lines ends at that width (atMost itself where the panel fits).
  void setWholeLines(std::function<int(int width, int atMost)> wholeLines);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void endAtWholeLine();
  std::function<int(int, int)> wholeLines_;
  int cut_ = 0;
};

}  // namespace hv::studio
