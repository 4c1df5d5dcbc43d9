// Play (Space): steps through the frames at 10 frames/s, each frame waiting for its analysis; Loop
// starts again at the first frame, otherwise playback stops at the last.
#pragma once

#include <QObject>

class QAbstractButton;
class QTimer;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class PlaybackBehavior : public QObject {
  Q_OBJECT

 public:
  PlaybackBehavior(QAbstractButton* play, QAbstractButton* loop, widgets::StudioDocument* document);

 private:
  void step();
  QAbstractButton* play_;
  QAbstractButton* loop_;
  widgets::StudioDocument* document_;
  QTimer* timer_;
};

}  // namespace hv::studio
