// The studio's frame analyses on a worker thread.
#include "hv/widgets/FrameAnalysisQueue.h"

#include "hv/core/Error.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/AnalysisStore.h"

#include <QtConcurrent/QtConcurrentRun>

namespace hv::widgets {

FrameAnalysisQueue::FrameAnalysisQueue(AnalysisStore* store, QObject* parent) : QObject(parent), store_(store) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, &FrameAnalysisQueue::finished);
}

FrameAnalysisQueue::~FrameAnalysisQueue() {
  watcher_.waitForFinished();
  prepared_.waitForFinished();
}

void FrameAnalysisQueue::reset(std::shared_ptr<const Pipeline> pipeline,
                               std::shared_ptr<const RecordingSource> recording) {
  // A running analysis holds its own references and finishes unseen (its generation is over): the GUI
  // does not wait for it.
  ++generation_;
  rendered_.clear();
  recent_.clear();
  stale_.clear();
  seeded_.clear();
  pending_.reset();
  analyzer_.reset();
  pipeline_ = std::move(pipeline);
  recording_ = std::move(recording);
  // The analyzer's options are the command line's (unless setOptions chose others): the ground-truth
  // centre where the frame has one, else the automatic locator with the model's cube, so that the studio
  // shows what `analyze` writes.
  options_ = chosen_;
  if (pipeline_ && recording_) analyzer_ = std::make_shared<RecordingAnalyzer>(*pipeline_, *recording_, options_);
}

const FrameAnalysis* FrameAnalysisQueue::analysis(int index) const {
  const auto it = rendered_.find(index);
  return it != rendered_.end() ? it->second.get() : store_->analysis(index);
}

QString FrameAnalysisQueue::failure(int index) const {
  const std::shared_ptr<const AnalysedFrame> kept = store_->get(index);
  return kept && !kept->ok() ? QString::fromStdString(kept->error) : QString();
}

void FrameAnalysisQueue::remember(int index, std::shared_ptr<FrameAnalysis> analysis) {
  rendered_[index] = std::move(analysis);
  recent_.remove(index);
  recent_.push_front(index);
  while (static_cast<int>(recent_.size()) > kRenderedFrames) {
    rendered_.erase(recent_.back());
    recent_.pop_back();
  }
}

void FrameAnalysisQueue::prepare(int index) {
  if (!analyzer_ || index < 0 || index >= recording_->frameCount() || stale_.count(index)) return;
  if (prepared_.isRunning() || (preparedIndex_ == index && preparedGeneration_ == generation_)) return;
  const std::shared_ptr<const AnalysedFrame> kept = store_->get(index);
  if (!kept || !kept->ok()) return;
  preparedIndex_ = index;
  preparedGeneration_ = generation_;
  const bool drawn = rendered_.count(index) > 0;
  prepared_ = QtConcurrent::run([recording = recording_, kept, index, drawn, prefilter = options_.prefilter] {
    Prepared out;
    out.kept = kept;
    try {
      out.frame = recording->frame(index);
      if (!drawn) out.analysis = std::make_shared<FrameAnalysis>(kept->rerender(*out.frame, prefilter));
    } catch (const std::exception&) {
      out.analysis.reset();  // request() draws them again, and says why they cannot be
    }
    return out;
  });
}

std::optional<DepthFrame> FrameAnalysisQueue::takePrepared(int index) {
  if (preparedIndex_ != index || preparedGeneration_ != generation_ || !prepared_.isValid()) return std::nullopt;
  preparedIndex_ = -1;
  Prepared out = prepared_.result();
  prepared_ = {};
  // Drawn from what is still kept for the frame (not re-seeded or analysed again meanwhile): shown as is.
  if (out.analysis && !stale_.count(index) && store_->get(index) == out.kept) remember(index, std::move(out.analysis));
  return std::move(out.frame);
}

void FrameAnalysisQueue::request(int index, const DepthFrame* frame) {
  if (!analyzer_) return;
  if (stale_.count(index)) {
    // analysed again below
  } else if (rendered_.count(index)) {
    remember(index, rendered_[index]);
    emit analysisReady(index);
    return;
  } else if (const std::shared_ptr<const AnalysedFrame> kept = store_->get(index)) {
    if (!kept->ok()) {
      emit analysisFailed(index, QString::fromStdString(kept->error));
      return;
    }
    try {
      const FrameAnalysis full = frame ? kept->rerender(*frame, options_.prefilter)
                                       : kept->rerender(recording_->frame(index), options_.prefilter);
      remember(index, std::make_shared<FrameAnalysis>(full));
      emit analysisReady(index);
    } catch (const Error& e) {
      // The numbers stay; only the views could not be drawn again (the frame changed or cannot be read).
      emit analysisFailed(index, QString::fromStdString(e.what()));
    }
    return;
  }
  if (watcher_.isRunning()) {
    pending_ = index;  // only the newest waiting request matters
    return;
  }
  start(index);
}

void FrameAnalysisQueue::reseed(int index, int u, int v, const DepthFrame* frame) {
  if (!analyzer_) return;
  analyzer_->seed(index, u, v);
  seeded_.insert(index);
  stale_.insert(index);
  // The automatic locator followed the hand into the frames after from the old centre: they are
  // analysed again when shown, following it from the seed.
  const bool tracked = options_.locator == LocatorMode::Automatic ||
                       (options_.locator == LocatorMode::Default && recording_->jointLayout().empty());
  for (int i = index + 1; tracked && i < store_->frameCount(); ++i) {
    if (store_->has(i) && !seeded_.count(i)) stale_.insert(i);
  }
  request(index, frame);
}

void FrameAnalysisQueue::start(int index) {
  stale_.erase(index);
  running_ = index;
  runningGeneration_ = generation_;
  // The worker holds the analyzer and what it reads (the pipeline, the recording) for as long as it runs.
  watcher_.setFuture(QtConcurrent::run(
      [analyzer = analyzer_, pipeline = pipeline_, recording = recording_, index, threads = threads_] {
        Outcome out;
        try {
          Pipeline::setCpuThreads(threads);
          auto analysis = std::make_shared<FrameAnalysis>();
          std::optional<Eigen::MatrixX3d> truth;
          const FrameResult result = analyzer->analyze(index, analysis.get(), &truth);
          if (result.ok()) {
            out.kept = AnalysedFrame::keep(index, result.name, *analysis, std::move(truth));
            out.analysis = std::move(analysis);
          } else {
            out.kept = AnalysedFrame::failed(index, result.name, result.error);
          }
        } catch (const std::exception& e) {
          out.kept = AnalysedFrame::failed(index, "frame " + std::to_string(index), e.what());
        }
        return out;
      }));
  emit busyChanged(true);
}

void FrameAnalysisQueue::finished() {
  Outcome outcome = watcher_.result();
  const int index = running_;
  const bool current = runningGeneration_ == generation_;
  const QString error = QString::fromStdString(outcome.kept.error);
  if (current) {
    store_->put(std::move(outcome.kept));
    if (outcome.analysis) remember(index, outcome.analysis);
  }
  if (pending_) {
    const int next = *pending_;
    pending_.reset();
    if (store_->has(next) || rendered_.count(next))
      request(next);
    else
      start(next);
  }
  if (!watcher_.isRunning()) emit busyChanged(false);
  if (!current) return;
  if (outcome.analysis)
    emit analysisReady(index);
  else
    emit analysisFailed(index, error);
}

}  // namespace hv::widgets
