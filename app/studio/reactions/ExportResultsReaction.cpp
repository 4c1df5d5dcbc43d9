// Exporting per-frame results.
#include "reactions/ExportResultsReaction.h"

#include "StatusReporter.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/BackgroundTask.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/RecordingRequired.h"

#include <QAction>
#include <QFileDialog>

namespace hv::studio {

ExportResultsReaction::ExportResultsReaction(QAction* action, widgets::StudioDocument* document,
                                             StatusReporter* reporter, Frames frames)
    : QObject(action), document_(document), reporter_(reporter), frames_(frames) {
  setObjectName(frames == Frames::All ? "exportAllResults" : "exportFrameResults");
  enableOnceARecordingIsOpen(action, document_);
  connect(action, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        reporter_->window(),
        frames_ == Frames::All ? tr("Export Results of All Frames") : tr("Export Results of This Frame"),
        "results.json", tr("HandView results (*.json);;CSV (*.csv);;UVD text (*.txt)"));
    if (!path.isEmpty()) exportTo(path);
  });
}

void ExportResultsReaction::exportTo(const QString& path) {
  if (!document_->isOpen()) {
    reporter_->error(tr("Open a recording first."));
    emit finished(false);
    return;
  }
  RecordingAnalyzerOptions options;
  options.selection = document_->selectionOptions();
  options.fullAnalysis = true;
  const std::shared_ptr<const Pipeline> pipeline = document_->pipeline();
  const int first = frames_ == Frames::All ? 0 : document_->frameIndex();
  const int last = frames_ == Frames::All ? document_->frameCount() : first + 1;
  options.locator = document_->analyzerOptions().locator;
  options.prefilter = document_->analyzerOptions().prefilter;
  // The task keeps the recording alive: opening another one meanwhile does not pull it away. The frames
  // already analysed are written from what the studio keeps; only the others are analysed.
  std::shared_ptr<const RecordingSource> recording = document_->sharedRecording();
  // What the store holds now (frames in its files are read by the worker, a chunk at a time).
  auto kept = std::make_shared<const widgets::AnalysisStore::Snapshot>(document_->store().snapshot());
  auto work = [pipeline, recording, options, first, last, kept,
               file = path.toStdString()](widgets::TaskProgress& progress) {
    progress.setTotal(last - first);
    RecordingAnalyzer analyzer(*pipeline, *recording, options);
    FrameResults results = analyzer.header();
    for (int i = first; i < last && !progress.cancelled(); ++i, progress.advance()) {
      const std::shared_ptr<const AnalysedFrame> f = kept->get(i);
      results.frames.push_back(f ? f->result(options.selection, options.fullAnalysis) : analyzer.analyze(i));
    }
    if (!progress.cancelled()) results.write(file);
  };
  widgets::BackgroundTask* task = widgets::BackgroundTask::start(
      tr("Exporting results\u2026"), work, reporter_->batchMode() ? nullptr : reporter_->window());
  connect(task, &widgets::BackgroundTask::finished, this,
          [this, path, count = last - first](const QString& error, bool cancelled) {
            if (!error.isEmpty())
              reporter_->error(error);
            else if (cancelled)
              reporter_->status(tr("Export cancelled; nothing written."));
            else
              reporter_->status(tr("Wrote %1 frame(s) of results to %2").arg(count).arg(path));
            emit finished(error.isEmpty() && !cancelled);
          });
}

}  // namespace hv::studio
