// Analyse All: the frames the store lacks, on several workers.
#include "hv/widgets/RecordingSweep.h"

#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/BackgroundTask.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace hv::widgets {

RecordingSweep::RecordingSweep(AnalysisStore* store, QObject* parent) : QObject(parent), store_(store) {}

RecordingSweep::~RecordingSweep() { clear(); }

void RecordingSweep::cancel() {
  if (task_) task_->cancel();
}

bool RecordingSweep::running() const { return task_ && task_->running(); }

int RecordingSweep::done() const { return store_->keptCount(); }

int RecordingSweep::total() const { return started_ || store_->keptCount() > 0 ? store_->frameCount() : 0; }

void RecordingSweep::clear() {
  delete task_;  // cancels the work and waits for it
  task_ = nullptr;
  started_ = false;
}

RecordingSweep::Plan RecordingSweep::plan(int cores) {
  const int usable = std::max(1, cores - 1);
  Plan p;
  // Past a few threads one frame's convolutions gain little from more: many cores run more frames at once,
  // two threads each, which also halves the workers' memory against one thread each.
  p.threads = usable >= 8 ? 2 : 1;
  p.workers = std::max(1, usable / p.threads);
  return p;
}

void RecordingSweep::start(std::shared_ptr<const Pipeline> pipeline, std::shared_ptr<const RecordingSource> recording,
                           const RecordingAnalyzerOptions& options, int workers) {
  clear();
  started_ = true;
  const Plan machine = plan(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  workers_ = workers > 0 ? workers : machine.workers;
  threads_ = workers > 0 ? std::max(1, machine.workers * machine.threads / workers) : machine.threads;
  const std::vector<int> todo = store_->missing();
  auto work = [store = store_, pipeline, recording, options, todo, workers = workers_,
               threads = threads_](TaskProgress& progress) {
    const int total = store->frameCount();
    progress.setTotal(total);
    for (int i = total - static_cast<int>(todo.size()); i > 0; --i) progress.advance();
    // Each worker takes the next frame in order, so that an automatic locator mostly follows the hand.
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto run = [&] {
      try {
        Pipeline::setCpuThreads(threads);  // this thread's OpenMP team
        RecordingAnalyzer analyzer(*pipeline, *recording, options);
        for (size_t k = next++; k < todo.size() && !progress.cancelled(); k = next++) {
          store->put(analyzer.analyzeAndKeep(todo[k]));
          progress.advance();
        }
      } catch (...) {
        std::lock_guard lock(failureMutex);
        if (!failure) failure = std::current_exception();
        next = todo.size();
      }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < std::min<int>(workers, static_cast<int>(todo.size())); ++t) threads.emplace_back(run);
    run();
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  };
  task_ = BackgroundTask::start(tr("Analysing every frame\u2026"), work, nullptr, this);
  connect(task_, &BackgroundTask::progressed, this, &RecordingSweep::progress);
  connect(task_, &BackgroundTask::finished, this, &RecordingSweep::finished);
}

std::vector<double> RecordingSweep::frameErrors(const SelectionOptions& options) const {
  return store_->frameErrors(options);
}

std::optional<MethodEvaluation> RecordingSweep::evaluation(const SelectionOptions& options) const {
  return store_->evaluation(options, "HandView");
}

}  // namespace hv::widgets
