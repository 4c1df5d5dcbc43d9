// The studio's frame analyses on a worker thread.
#include "hv/widgets/FrameAnalysisQueue.h"

#include "hv/io/RecordingAnalyzer.h"

#include <QtConcurrent/QtConcurrentRun>

namespace hv::widgets {

FrameAnalysisQueue::FrameAnalysisQueue(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, &FrameAnalysisQueue::finished);
}

FrameAnalysisQueue::~FrameAnalysisQueue() { watcher_.waitForFinished(); }

void FrameAnalysisQueue::reset(std::shared_ptr<const Pipeline> pipeline,
                               std::shared_ptr<const RecordingSource> recording) {
  // A running analysis holds its own references and finishes unseen (its generation is over): the GUI
  // does not wait for it.
  ++generation_;
  cache_.clear();
  failures_.clear();
  recent_.clear();
  pending_.reset();
  analyzer_.reset();
  pipeline_ = std::move(pipeline);
  recording_ = std::move(recording);
  // The analyzer's options are the command line's defaults: the ground-truth centre where the frame has
  // one, else the automatic locator with the model's cube, so that the studio shows what `analyze` writes.
  if (pipeline_ && recording_)
    analyzer_ = std::make_shared<RecordingAnalyzer>(*pipeline_, *recording_, RecordingAnalyzerOptions());
}

const FrameAnalysis* FrameAnalysisQueue::analysis(int index) const {
  const auto it = cache_.find(index);
  return it == cache_.end() ? nullptr : it->second.get();
}

QString FrameAnalysisQueue::failure(int index) const {
  const auto it = failures_.find(index);
  return it == failures_.end() ? QString() : it->second;
}

void FrameAnalysisQueue::request(int index) {
  if (!analyzer_) return;
  if (cache_.count(index)) {
    recent_.remove(index);
    recent_.push_front(index);
    emit analysisReady(index);
    return;
  }
  if (watcher_.isRunning()) {
    pending_ = index;  // only the newest waiting request matters
    return;
  }
  start(index);
}

void FrameAnalysisQueue::start(int index) {
  running_ = index;
  runningGeneration_ = generation_;
  // The worker holds the analyzer and what it reads (the pipeline, the recording) for as long as it runs.
  watcher_.setFuture(QtConcurrent::run([analyzer = analyzer_, pipeline = pipeline_, recording = recording_, index] {
    Outcome out;
    try {
      auto analysis = std::make_shared<FrameAnalysis>();
      const FrameResult result = analyzer->analyze(index, analysis.get());
      if (result.ok())
        out.analysis = std::move(analysis);
      else
        out.error = result.error;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }));
  emit busyChanged(true);
}

void FrameAnalysisQueue::finished() {
  const Outcome outcome = watcher_.result();
  const int index = running_;
  const bool current = runningGeneration_ == generation_;
  if (current) {
    if (outcome.analysis) {
      cache_[index] = outcome.analysis;
      failures_.erase(index);
      recent_.remove(index);
      recent_.push_front(index);
      while (static_cast<int>(recent_.size()) > kCacheFrames) {
        cache_.erase(recent_.back());
        recent_.pop_back();
      }
    } else {
      failures_[index] = QString::fromStdString(outcome.error);
    }
  }
  if (pending_) {
    const int next = *pending_;
    pending_.reset();
    start(next);
  } else {
    emit busyChanged(false);
  }
  if (!current) return;
  if (outcome.analysis)
    emit analysisReady(index);
  else
    emit analysisFailed(index, failures_[index]);
}

}  // namespace hv::widgets
