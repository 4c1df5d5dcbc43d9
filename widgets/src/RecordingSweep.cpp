// Analyse All: every frame of a recording on a worker thread.
#include "hv/widgets/RecordingSweep.h"

#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/BackgroundTask.h"

#include <cmath>
#include <limits>

namespace hv::widgets {

RecordingSweep::RecordingSweep(QObject* parent) : QObject(parent) {}

RecordingSweep::~RecordingSweep() { clear(); }

void RecordingSweep::cancel() {
  if (task_) task_->cancel();
}

bool RecordingSweep::running() const { return task_ && task_->running(); }

int RecordingSweep::done() const { return task_ ? task_->progress().done() : 0; }

void RecordingSweep::clear() {
  delete task_;  // cancels the work and waits for it: frames_ is the worker's until then
  task_ = nullptr;
  frames_.clear();
  total_ = 0;
}

void RecordingSweep::start(std::shared_ptr<const Pipeline> pipeline, std::shared_ptr<const RecordingSource> recording) {
  clear();
  total_ = recording->frameCount();
  frames_.assign(static_cast<size_t>(total_), Frame());
  auto work = [this, pipeline, recording](TaskProgress& progress) {
    progress.setTotal(total_);
    RecordingAnalyzerOptions options;
    RecordingAnalyzer analyzer(*pipeline, *recording, options);
    const std::string layout = pipeline->bundle().info().jointLayout;
    for (int i = 0; i < total_ && !progress.cancelled(); ++i, progress.advance()) {
      FrameAnalysis a;
      if (!analyzer.analyze(i, &a).ok()) continue;
      a.renderedViewsMm.clear();
      a.renderedViewsMm.shrink_to_fit();
      Frame& f = frames_[static_cast<size_t>(i)];
      try {
        const DepthFrame frame = recording->frame(i);
        if (frame.groundTruthXyzMm && frame.layoutName == layout) f.truth = *frame.groundTruthXyzMm;
      } catch (const std::exception&) {
      }
      f.analysis = std::move(a);
    }
  };
  task_ = BackgroundTask::start(tr("Analysing every frame\u2026"), work, nullptr, this);
  connect(task_, &BackgroundTask::progressed, this, &RecordingSweep::progress);
  connect(task_, &BackgroundTask::finished, this, &RecordingSweep::finished);
}

std::vector<double> RecordingSweep::frameErrors(const SelectionOptions& options) const {
  std::vector<double> out(frames_.size(), std::numeric_limits<double>::quiet_NaN());
  if (running()) return out;  // the worker is still filling frames_
  for (size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (!f.analysis || !f.truth) continue;
    try {
      out[i] = (select(*f.analysis, options).xyzMm - *f.truth).rowwise().norm().mean();
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::optional<MethodEvaluation> RecordingSweep::evaluation(const SelectionOptions& options) const {
  if (running()) return std::nullopt;
  std::vector<Eigen::MatrixX3d> truth, predicted;
  for (const Frame& f : frames_) {
    if (!f.analysis || !f.truth) continue;
    try {
      predicted.push_back(select(*f.analysis, options).xyzMm);
    } catch (const std::exception&) {
      continue;
    }
    truth.push_back(*f.truth);
  }
  if (truth.empty()) return std::nullopt;
  return Evaluation::evaluate("HandView", truth, predicted);
}

}  // namespace hv::widgets
