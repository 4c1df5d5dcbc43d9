#include "RecordingSweep.h"

#include "hv/io/RecordingAnalyzer.h"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <limits>

namespace hv::studio {

RecordingSweep::RecordingSweep(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, &RecordingSweep::finished);
}

RecordingSweep::~RecordingSweep() {
  cancel_ = true;
  watcher_.waitForFinished();
}

void RecordingSweep::cancel() { cancel_ = true; }

void RecordingSweep::clear() {
  cancel();
  watcher_.waitForFinished();
  frames_.clear();
  done_ = 0;
  total_ = 0;
}

void RecordingSweep::start(std::shared_ptr<const Pipeline> pipeline, const RecordingSource* recording) {
  clear();
  cancel_ = false;
  total_ = recording->frameCount();
  frames_.assign(static_cast<size_t>(total_), Frame());
  auto* ticker = new QTimer(this);  // progress from the worker's counter, on the GUI thread
  connect(ticker, &QTimer::timeout, this, [this] { emit progress(done_, total_); });
  connect(&watcher_, &QFutureWatcherBase::finished, ticker, &QObject::deleteLater);
  ticker->start(250);
  watcher_.setFuture(QtConcurrent::run([this, pipeline, recording] {
    RecordingAnalyzerOptions options;
    RecordingAnalyzer analyzer(*pipeline, *recording, options);
    const std::string layout = pipeline->bundle().info().jointLayout;
    for (int i = 0; i < total_ && !cancel_; ++i, ++done_) {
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
  }));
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

std::vector<double> RecordingSweep::jointErrors(const SelectionOptions& options, std::vector<double>* frameMaxErrors) const {
  std::vector<double> sum;
  int count = 0;
  if (frameMaxErrors) frameMaxErrors->clear();
  if (running()) return sum;
  for (const Frame& f : frames_) {
    if (!f.analysis || !f.truth) continue;
    Eigen::VectorXd e;
    try {
      e = (select(*f.analysis, options).xyzMm - *f.truth).rowwise().norm();
    } catch (const std::exception&) {
      continue;
    }
    if (sum.empty()) sum.assign(static_cast<size_t>(e.size()), 0.0);
    for (Eigen::Index j = 0; j < e.size(); ++j) sum[static_cast<size_t>(j)] += e[j];
    if (frameMaxErrors) frameMaxErrors->push_back(e.maxCoeff());
    ++count;
  }
  for (double& s : sum) s /= std::max(1, count);
  return sum;
}

}  // namespace hv::studio
