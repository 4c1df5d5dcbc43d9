// The frame timeline: one column per frame coloured by its fused error (green to red; grey where unknown)
// so that the worst frames stand out, the current frame marked; a click or drag jumps there. With a second
// run loaded it shows, per frame, how far the two runs' fused poses are apart (light to deep violet).
#pragma once

#include <QImage>
#include <QWidget>
#include <vector>

namespace hv::widgets {

class StudioDocument;

class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  // The document's frames, their errors from its sweep under its selection options, and the frames its
  // annotations match under the mark filter; a click goes to a frame.
  explicit TimelineWidget(StudioDocument* document, QWidget* parent = nullptr);
  // Repeated calls walk the frames from the largest error down: the worst frame, unless `from` is where
  // the last call led, then the next in descending-error order (wrapping). -1 without errors.
  int nextWorst(int from);
  // The same walk over the two runs' per-frame difference (StudioDocument::runDifferences); -1 without
  // a second run or common frames.
  int nextBiggestDisagreement(int from);
  bool showsDifferences() const { return !differences_.empty(); }
  // Frames whose annotation matches `filter` (FrameAnnotation::matches) get a magenta tick above them.
  void setMarkFilter(const QString& filter);
  // The next marked frame after `from` (wrapping); -1 when none is marked.
  int nextMarked(int from) const;
  QSize sizeHint() const override { return {600, 36}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  void setFrameCount(int count);
  void refreshErrors();
  void refreshDifferences();
  // `order`: the frames with a value, largest first, made on the first call after the values changed.
  static int nextLargest(const std::vector<double>& values, std::vector<int>& order, int from, int& last);
  void stripChanged();  // the values or marks: the strip is drawn anew
  void refreshMarks();
  int frameAt(int x) const;
  StudioDocument* document_;
  QString filter_ = "all";
  int count_ = 0, current_ = 0, lastWorst_ = -1;
  std::vector<double> errors_, differences_;  // differences_: empty without a second run
  std::vector<int> errorOrder_, differenceOrder_;
  int lastDisagreement_ = -1;
  std::vector<bool> marks_;
  // The strip of every frame's colour, one pixel column at a time (a column of many frames shows their
  // largest value); the current frame's line is drawn over it, so that a frame step draws only that.
  QImage strip_;
};

}  // namespace hv::widgets
