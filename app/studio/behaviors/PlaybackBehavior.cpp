// Playback of the recording.
#include "behaviors/PlaybackBehavior.h"

#include "hv/widgets/StudioDocument.h"

#include <QAbstractButton>
#include <QLabel>
#include <QTimer>
#include <algorithm>

namespace hv::studio {

namespace {
constexpr size_t kRateWindow = 12;  // frames the shown rate is taken over
}

PlaybackBehavior::PlaybackBehavior(QAbstractButton* play, QAbstractButton* loop, QLabel* rate,
                                   widgets::StudioDocument* document)
    : QObject(play),
      play_(play),
      loop_(loop),
      rate_(rate),
      document_(document),
      timer_(new QTimer(this)),
      key_(play->shortcut()) {
  timer_->setSingleShot(true);
  connect(play_, &QAbstractButton::toggled, this, [this](bool on) { on ? start() : stop(); });
  connect(timer_, &QTimer::timeout, this, &PlaybackBehavior::advance);
  connect(document_, &widgets::StudioDocument::analysisReady, this, &PlaybackBehavior::arrived);
  connect(document_, &widgets::StudioDocument::analysisFailed, this, &PlaybackBehavior::arrived);
  connect(document_, &widgets::StudioDocument::recordingOpened, this, [this] { play_->setChecked(false); });
  // A frame chosen elsewhere while playing (the timeline, a key) is where playback goes on from.
  connect(document_, &widgets::StudioDocument::frameChanged, this, [this](int index) {
    if (playing() && !inStep_) {
      awaiting_ = index;
      ahead_ = -1;
    }
  });
}

bool PlaybackBehavior::playing() const { return play_->isChecked(); }

double PlaybackBehavior::framesPerSecond() const {
  if (shownAtMs_.size() < 2) return 0;
  return 1000.0 * static_cast<double>(shownAtMs_.size() - 1) /
         static_cast<double>(std::max<qint64>(1, shownAtMs_.back() - shownAtMs_.front()));
}

void PlaybackBehavior::start() {
  // A button's new text makes its shortcut the text's mnemonic: Space would start playback but never pause it.
  play_->setText(tr("Pause"));
  play_->setShortcut(key_);
  shownAtMs_.clear();
  waitedAt_.clear();
  clock_.start();
  if (!document_->isOpen()) {
    play_->setChecked(false);
    return;
  }
  rate_->setText(tr("starting\u2026"));
  timer_->start(0);
}

void PlaybackBehavior::stop() {
  play_->setText(tr("Play"));
  play_->setShortcut(key_);
  timer_->stop();
  awaiting_ = -1;
  ahead_ = -1;
  rate_->clear();
}

int PlaybackBehavior::nextFrame() const {
  const int next = document_->frameIndex() + 1;
  if (next < document_->frameCount()) return next;
  return loop_->isChecked() ? 0 : -1;
}

void PlaybackBehavior::advance() {
  if (!playing() || !document_->isOpen()) return;
  const int next = nextFrame();
  if (next < 0) {
    play_->setChecked(false);
    return;
  }
  if (!document_->analysed(next)) {
    // Shown once analysed: until then the last frame stays whole, not a new depth image with no views.
    ahead_ = next;
    rate_->setText(tr("analysing frame %1\u2026").arg(next + 1));
    document_->analyseFrame(next);
    return;
  }
  waited_ = false;
  show(next);
}

void PlaybackBehavior::show(int index) {
  awaiting_ = index;
  inStep_ = true;
  document_->goToFrame(index);
  inStep_ = false;
  if (document_->frameIndex() != index) play_->setChecked(false);  // unreadable: said so as a problem
}

void PlaybackBehavior::arrived(int index) {
  if (!playing()) return;
  if (index == ahead_) {
    ahead_ = -1;
    waited_ = true;
    show(index);
    return;
  }
  if (index != awaiting_ || index != document_->frameIndex()) return;
  awaiting_ = -1;
  shownAtMs_.push_back(clock_.elapsed());
  waitedAt_.push_back(waited_);
  while (shownAtMs_.size() > kRateWindow) shownAtMs_.pop_front(), waitedAt_.pop_front();
  showRate();  // before the news: what hears of the frame reads the rate it was shown at
  emit frameShown(index);
  scheduleNext();
  // The next frame is read and its views drawn on a worker while this one is painted.
  if (const int next = nextFrame(); next >= 0) document_->prepareFrame(next);
}

void PlaybackBehavior::scheduleNext() {
  // The frame's widgets repaint in this turn of the event loop; the next frame waits out the rest of
  // its time slot after that.
  const qint64 slotMs = 1000 / kFramesPerSecond;
  const qint64 sinceMs = shownAtMs_.size() >= 2 ? clock_.elapsed() - shownAtMs_[shownAtMs_.size() - 2] : 0;
  timer_->start(static_cast<int>(std::clamp<qint64>(slotMs - sinceMs, 0, slotMs)));
}

void PlaybackBehavior::showRate() {
  const double fps = framesPerSecond();
  if (fps <= 0) return;
  const QString number = QString::number(fps, 'f', fps < 10 ? 1 : 0);
  // One analysed frame in the window is enough to say so: its wait dominates the rate.
  const bool waited = std::count(waitedAt_.begin(), waitedAt_.end(), true) > 0;
  rate_->setText(waited ? tr("analysing as it plays, %1 fps").arg(number) : tr("playing %1 fps").arg(number));
  rate_->setToolTip(waited ? tr("Frames not analysed yet are analysed as playback reaches them; none is skipped.")
                           : tr("Every frame is shown with its kept analysis."));
}

}  // namespace hv::studio
