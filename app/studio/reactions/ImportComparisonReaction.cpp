// Importing other methods' results.
#include "reactions/ImportComparisonReaction.h"

#include "StatusReporter.h"
#include "hv/io/UvdResultScoring.h"
#include "hv/widgets/BackgroundTask.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/DialogFolder.h"
#include "reactions/RecordingRequired.h"

#include <QAction>
#include <QFileDialog>
#include <memory>

namespace hv::studio {

ImportComparisonReaction::ImportComparisonReaction(QAction* action, widgets::StudioDocument* document,
                                                   StatusReporter* reporter)
    : QObject(action), document_(document), reporter_(reporter) {
  enableOnceARecordingIsOpen(action, document_);
  connect(action, &QAction::triggered, this, [this] {
    const QStringList paths = QFileDialog::getOpenFileNames(reporter_->window(), tr("Import Results for Comparison"),
                                                            DialogFolder::start("comparison", document_),
                                                            tr("UVD text (*.txt);;All files (*)"));
    if (!paths.isEmpty()) DialogFolder::remember("comparison", paths.first());
    import(paths);
  });
}

void ImportComparisonReaction::import(const QStringList& paths) {
  queue_ << paths;
  if (!running_) next();
}

void ImportComparisonReaction::next() {
  if (queue_.isEmpty()) return;
  const QString path = queue_.takeFirst();
  if (!document_->isOpen()) {
    reporter_->error(tr("Open a recording first."));
    emit finished(false);
    next();
    return;
  }
  running_ = true;
  auto scored = std::make_shared<MethodEvaluation>();
  std::shared_ptr<const RecordingSource> recording = document_->sharedRecording();
  // Every frame's ground truth is read (depth images included): off the GUI thread.
  auto work = [scored, recording, file = path.toStdString()](widgets::TaskProgress&) {
    *scored = UvdResultScoring::score(file, *recording);
  };
  widgets::BackgroundTask* task = widgets::BackgroundTask::start(
      tr("Scoring %1\u2026").arg(path), work, reporter_->batchMode() ? nullptr : reporter_->window());
  connect(task, &widgets::BackgroundTask::finished, this, [this, scored, recording](const QString& error, bool) {
    running_ = false;
    const bool imported = error.isEmpty() && recording == document_->sharedRecording();
    if (!error.isEmpty()) {
      reporter_->error(error);
    } else if (imported) {
      document_->addComparison(*scored);
      reporter_->status(tr("Imported %1: mean error %2 mm over %3 frames")
                            .arg(QString::fromStdString(scored->name))
                            .arg(scored->meanErrorMm, 0, 'f', 2)
                            .arg(scored->frames));
    }
    emit finished(imported);
    next();
  });
}

}  // namespace hv::studio
