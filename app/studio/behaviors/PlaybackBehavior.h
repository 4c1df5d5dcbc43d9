// Play (Space): steps through every frame in order at up to kFramesPerSecond. A frame whose analysis is
// kept shows at once; one that is not is analysed first, while the frame before stays on screen whole
// (its views, its cameras), and shows once it is, so no frame is ever skipped nor shown half. The rate
// label says which of the two is happening ("playing 24 fps" or "analysing as it plays, 0.4 fps").
// Loop starts again at the first frame, otherwise playback stops at the last.
#pragma once

#include <QElapsedTimer>
#include <QKeySequence>
#include <QObject>
#include <deque>

class QAbstractButton;
class QLabel;
class QTimer;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class PlaybackBehavior : public QObject {
  Q_OBJECT

 public:
  static constexpr int kFramesPerSecond = 25;
  PlaybackBehavior(QAbstractButton* play, QAbstractButton* loop, QLabel* rate, widgets::StudioDocument* document);
  bool playing() const;
  double framesPerSecond() const;  // over the last frames shown; 0 before two

 signals:
  void frameShown(int index);  // playback moved on to `index`, its analysis (or its failure) drawn

 private:
  void start();
  void stop();
  int nextFrame() const;  // after the current one, -1 at the end without Loop
  void advance();
  void show(int index);
  void arrived(int index);
  void scheduleNext();
  void showRate();
  QAbstractButton* play_;
  QAbstractButton* loop_;
  QLabel* rate_;
  widgets::StudioDocument* document_;
  QTimer* timer_;
  QKeySequence key_;  // the button's shortcut, which a new text would drop
  QElapsedTimer clock_;
  std::deque<qint64> shownAtMs_;
  std::deque<bool> waitedAt_;  // whether each of them waited for its analysis
  int awaiting_ = -1;          // the frame whose analysis playback waits for, shown
  int ahead_ = -1;             // the frame analysed before it is shown
  bool waited_ = false;        // the frame being shown did
  bool inStep_ = false;
};

}  // namespace hv::studio
