// Filming playback.
#include "reactions/ExportVideoReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/io/VideoFile.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/RecordingRequired.h"

#include <QAction>
#include <QFileDialog>
#include <QProgressDialog>
#include <QTimer>
#include <QWidget>
#include <algorithm>

namespace hv::studio {

ExportVideoReaction::ExportVideoReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(action), document_(document), reporter_(reporter) {
  enableOnceARecordingIsOpen(action, document_);
  connect(action, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(reporter_->window(), tr("Export Video"), "playback.avi",
                                                      tr("AVI, Motion JPEG (*.avi);;MPEG-4 (*.mp4)"));
    if (!path.isEmpty()) exportTo(path, 0, document_->frameCount());
  });
  auto arrived = [this](int index) {
    // A zero timer: the widgets take the analysis (and lay themselves out) before the window is filmed.
    if (index == current_) QTimer::singleShot(0, this, [this, index] { film(index); });
  };
  connect(document_, &widgets::StudioDocument::analysisReady, this, arrived);
  connect(document_, &widgets::StudioDocument::analysisFailed, this, arrived);
}

ExportVideoReaction::~ExportVideoReaction() = default;

void ExportVideoReaction::exportTo(const QString& path, int first, int last, double framesPerSecond) {
  if (running()) {
    reporter_->error(tr("A video is being exported already."));
    emit finished(false);
    return;
  }
  if (!document_->isOpen()) {
    reporter_->error(tr("Open a recording first."));
    emit finished(false);
    return;
  }
  path_ = path;
  first_ = std::clamp(first, 0, document_->frameCount() - 1);
  last_ = std::clamp(last, first_ + 1, document_->frameCount());
  framesPerSecond_ = framesPerSecond;
  video_.reset();
  if (!reporter_->batchMode()) {
    progress_ = new QProgressDialog(tr("Exporting video\u2026"), tr("Cancel"), first_, last_, reporter_->window());
    progress_->setWindowModality(Qt::WindowModal);
    progress_->setMinimumDuration(500);
    connect(progress_, &QProgressDialog::canceled, this,
            [this] { end(Outcome::Cancelled, tr("Video export cancelled; nothing written.")); });
  }
  show(first_);
}

void ExportVideoReaction::show(int index) {
  current_ = index;
  if (progress_) progress_->setValue(index);
  document_->goToFrame(index);  // its analysis (kept or new) or its failure is signalled: film() follows
  if (document_->frameIndex() != index)
    end(Outcome::Failed, tr("Frame %1 cannot be read: the video stops.").arg(index + 1));
}

void ExportVideoReaction::film(int index) {
  if (index != current_) return;  // cancelled, or filmed already
  current_ = -2;                  // until the next frame is shown: a late signal for this one films nothing
  try {
    const QImage image = reporter_->window()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    if (!video_)
      video_ = std::make_unique<VideoFile>(path_.toStdString(), image.width(), image.height(), framesPerSecond_);
    video_->add(image.constBits(), static_cast<int>(image.bytesPerLine()));
    if (index + 1 < last_) {
      show(index + 1);
      return;
    }
    video_->close();
  } catch (const Error& e) {
    end(Outcome::Failed, QString::fromStdString(e.what()));
    return;
  }
  end(Outcome::Written, tr("Wrote %1 frames of video to %2").arg(last_ - first_).arg(path_));
}

void ExportVideoReaction::end(Outcome outcome, const QString& message) {
  if (current_ == -1) return;
  current_ = -1;
  video_.reset();  // an unfinished file goes with it
  if (progress_) {
    progress_->disconnect(this);
    progress_->deleteLater();
    progress_ = nullptr;
  }
  if (outcome == Outcome::Failed)
    reporter_->error(message);
  else
    reporter_->status(message);
  emit finished(outcome == Outcome::Written);
}

}  // namespace hv::studio
