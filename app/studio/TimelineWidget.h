// The frame timeline: one column per frame coloured by its fused error (green to red; grey where unknown)
// so that the worst frames stand out, the current frame marked; a click or drag jumps there.
#pragma once

#include <QWidget>
#include <vector>

namespace hv::studio {

class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineWidget(QWidget* parent = nullptr);
  void setFrameCount(int count);
  void setErrors(const std::vector<double>& errorsMm);  // NaN: not analysed or no ground truth
  void setCurrent(int frame);
  // Repeated calls walk the frames from the largest error down: the worst frame, unless `from` is where
  // the last call led, then the next in descending-error order (wrapping). -1 without errors.
  int nextWorst(int from);
  // Frames the timeline's filter matches (tagged, flagged, corrected...): a magenta tick above each.
  void setMarks(const std::vector<bool>& marks);
  // The next marked frame after `from` (wrapping); -1 when none is marked.
  int nextMarked(int from) const;
  QSize sizeHint() const override { return {600, 36}; }

 signals:
  void frameRequested(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  int frameAt(int x) const;
  int count_ = 0, current_ = 0, lastWorst_ = -1;
  std::vector<double> errors_;
  std::vector<bool> marks_;
};

}  // namespace hv::studio
