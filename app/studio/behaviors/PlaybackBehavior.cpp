// Playback of the recording.
#include "behaviors/PlaybackBehavior.h"

#include "hv/widgets/StudioDocument.h"

#include <QAbstractButton>
#include <QTimer>

namespace hv::studio {

PlaybackBehavior::PlaybackBehavior(QAbstractButton* play, QAbstractButton* loop, widgets::StudioDocument* document)
    : QObject(play), play_(play), loop_(loop), document_(document), timer_(new QTimer(this)) {
  timer_->setInterval(100);
  connect(play_, &QAbstractButton::toggled, this, [this](bool on) {
    play_->setText(on ? tr("Pause") : tr("Play"));
    on ? timer_->start() : timer_->stop();
  });
  connect(timer_, &QTimer::timeout, this, &PlaybackBehavior::step);
}

void PlaybackBehavior::step() {
  if (!document_->isOpen() || document_->analysing()) return;
  int next = document_->frameIndex() + 1;
  if (next >= document_->frameCount()) {
    if (!loop_->isChecked()) {
      play_->setChecked(false);
      return;
    }
    next = 0;
  }
  document_->goToFrame(next);
}

}  // namespace hv::studio
