// Long work off the GUI thread, the one way the studio runs it: a QFuture watched from the GUI thread,
// progress read from the worker's counter, cancel, an optional progress dialog, and one finished()
// signal. The GUI thread never waits for it (only a task's owner going away does).
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

class QProgressDialog;
class QTimer;
class QWidget;

namespace hv::widgets {

// What the worker sees of its task: how far it is, and whether it was cancelled.
class TaskProgress {
 public:
  void setTotal(int total) { total_ = total; }
  void advance() { ++done_; }
  bool cancelled() const { return cancelled_; }
  int done() const { return done_; }
  int total() const { return total_; }
  void cancel() { cancelled_ = true; }

 private:
  std::atomic<int> done_{0}, total_{0};
  std::atomic<bool> cancelled_{false};
};

class BackgroundTask : public QObject {
  Q_OBJECT

 public:
  // Runs `work` on a worker thread; an exception it throws becomes finished()'s error. With a
  // `dialogParent`, a window-modal progress dialog with Cancel shows after half a second. The task
  // deletes itself after finished() unless `owner` keeps it (owner: its QObject parent instead).
  static BackgroundTask* start(const QString& label, std::function<void(TaskProgress&)> work, QWidget* dialogParent,
                               QObject* owner = nullptr);
  ~BackgroundTask() override;  // cancels and waits for the work

  void cancel() { progress_->cancel(); }
  bool running() const { return watcher_.isRunning(); }
  const TaskProgress& progress() const { return *progress_; }
  // Blocks until the work has stopped (for owners that must not outlive it); finished() follows later.
  void waitForFinished() { watcher_.waitForFinished(); }

 signals:
  void progressed(int done, int total);  // about ten times a second while running
  // `error` is empty when the work succeeded; `cancelled` when it was stopped.
  void finished(const QString& error, bool cancelled);

 private:
  BackgroundTask(QObject* parent, bool deleteWhenDone);
  void done();

  std::shared_ptr<TaskProgress> progress_ = std::make_shared<TaskProgress>();
  std::shared_ptr<QString> error_ = std::make_shared<QString>();
  QFutureWatcher<void> watcher_;
  QProgressDialog* dialog_ = nullptr;
  QTimer* ticker_ = nullptr;
  bool deleteWhenDone_ = true;
};

}  // namespace hv::widgets
