// Background work with progress and cancel.
#include "hv/widgets/BackgroundTask.h"

#include <QApplication>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>

namespace hv::widgets {

BackgroundTask::BackgroundTask(QObject* parent, bool deleteWhenDone)
    : QObject(parent), deleteWhenDone_(deleteWhenDone) {}

BackgroundTask::~BackgroundTask() {
  // Its owner going away while the work runs: the work stops at its next check and is waited for.
  progress_->cancel();
  watcher_.waitForFinished();
}

BackgroundTask* BackgroundTask::start(const QString& label, std::function<void(TaskProgress&)> work,
                                      QWidget* dialogParent, QObject* owner) {
  QObject* parent = owner ? owner : dialogParent ? static_cast<QObject*>(dialogParent) : qApp;
  auto* task = new BackgroundTask(parent, owner == nullptr);
  // The worker only counts; the GUI thread reads the count.
  task->ticker_ = new QTimer(task);
  connect(task->ticker_, &QTimer::timeout, task,
          [task] { emit task->progressed(task->progress_->done(), task->progress_->total()); });
  task->ticker_->start(100);
  if (dialogParent) {
    task->dialog_ = new QProgressDialog(label, tr("Cancel"), 0, 0, dialogParent);
    task->dialog_->setWindowModality(Qt::WindowModal);
    task->dialog_->setMinimumDuration(500);
    task->dialog_->setAutoClose(false);
    task->dialog_->setAutoReset(false);
    connect(task->dialog_, &QProgressDialog::canceled, task, &BackgroundTask::cancel);
    connect(task, &BackgroundTask::progressed, task->dialog_, [dialog = task->dialog_](int done, int total) {
      dialog->setMaximum(total);
      dialog->setValue(done);
    });
  }
  connect(&task->watcher_, &QFutureWatcherBase::finished, task, &BackgroundTask::done);
  task->watcher_.setFuture(
      QtConcurrent::run([work = std::move(work), progress = task->progress_, error = task->error_] {
        try {
          work(*progress);
        } catch (const std::exception& e) {
          *error = QString::fromStdString(e.what());
        }
      }));
  return task;
}

void BackgroundTask::done() {
  ticker_->stop();
  emit progressed(progress_->done(), progress_->total());
  if (dialog_) dialog_->deleteLater();
  dialog_ = nullptr;
  emit finished(*error_, progress_->cancelled());
  if (deleteWhenDone_) deleteLater();
}

}  // namespace hv::widgets
