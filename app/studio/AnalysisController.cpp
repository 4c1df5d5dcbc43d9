#include "AnalysisController.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"

#include <QtConcurrent/QtConcurrentRun>
#include <cstdlib>
#include <thread>

namespace hv::studio {

AnalysisController::AnalysisController(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, &AnalysisController::finished);
}

AnalysisController::~AnalysisController() { watcher_.waitForFinished(); }

void AnalysisController::loadDefaultModel() {
  const char* env = std::getenv("HANDVIEW_MODEL");
  const std::string directory = env ? env : HV_DEFAULT_MODEL_DIR;
  std::string why = "no trained model in " + directory;
  if (FileSystem::isFile(FileSystem::join(directory, "model.json"))) {
    try {
      setBundle(ModelBundle::load(directory));
      return;
    } catch (const Error& e) {
      why = e.what();  // the model label shows why the studio runs random weights
    }
  }
  ModelBundleInfo info;
  info.name = "random weights (" + why + ")";
  info.jointLayout = JointLayout::handView21().name;
  info.backbone = "resnet18";
  setBundle(ModelBundle::createRandom(info, 0));
}

void AnalysisController::loadModel(const QString& directory) { setBundle(ModelBundle::load(directory.toStdString())); }

void AnalysisController::setBundle(std::shared_ptr<ModelBundle> bundle) {
  watcher_.waitForFinished();
  bundle_ = std::move(bundle);
  pipeline_ = std::make_shared<Pipeline>(bundle_, PipelineOptions::fastest(fastestDevice()));
  // The networks take all cores but one: the GUI thread keeps one, so the window stays responsive.
  Pipeline::setCpuThreads(static_cast<int>(std::thread::hardware_concurrency()) - 1);
  clear();
  emit modelChanged();
}

QString AnalysisController::modelDescription() const {
  if (!bundle_) return tr("no model");
  const ModelBundleInfo& i = bundle_->info();
  QString text = QString::fromStdString(i.name) + " (" + QString::fromStdString(i.backbone) + ")";
  if (i.randomWeights) text += tr(" \u2014 RANDOM, UNTRAINED WEIGHTS: the poses mean nothing");
  return text;
}

void AnalysisController::clear() {
  ++generation_;
  cache_.clear();
  recent_.clear();
  pending_.reset();
}

const FrameAnalysis* AnalysisController::analysis(int index) const {
  const auto it = cache_.find(index);
  return it == cache_.end() ? nullptr : it->second.get();
}

void AnalysisController::request(int index, const DepthFrame& frame, const Eigen::Vector3d& centreUvd) {
  if (cache_.count(index)) {
    recent_.remove(index);
    recent_.push_front(index);
    emit analysisReady(index);
    return;
  }
  Request r{index, frame, centreUvd};
  if (watcher_.isRunning()) {
    pending_ = std::move(r);  // only the newest waiting request matters
    return;
  }
  start(std::move(r));
}

void AnalysisController::start(Request r) {
  running_ = r.index;
  runningGeneration_ = generation_;
  auto error = std::make_shared<std::string>();
  runningError_ = error;
  std::shared_ptr<Pipeline> pipeline = pipeline_;
  watcher_.setFuture(QtConcurrent::run([pipeline, r = std::move(r), error]() -> std::shared_ptr<FrameAnalysis> {
    try {
      return std::make_shared<FrameAnalysis>(pipeline->analyze(r.frame, r.centre));
    } catch (const std::exception& e) {
      *error = e.what();
      return nullptr;
    }
  }));
  emit busyChanged(true);
}

void AnalysisController::finished() {
  std::shared_ptr<FrameAnalysis> result = watcher_.result();
  const std::string error = *runningError_;
  const int index = running_;
  const bool current = runningGeneration_ == generation_;
  if (current && result) {
    cache_[index] = std::move(result);
    recent_.remove(index);
    recent_.push_front(index);
    while (static_cast<int>(recent_.size()) > kCacheFrames) {
      cache_.erase(recent_.back());
      recent_.pop_back();
    }
  }
  if (pending_) {
    Request next = std::move(*pending_);
    pending_.reset();
    start(std::move(next));
  } else {
    emit busyChanged(false);
  }
  if (!current) return;
  if (analysis(index)) {
    emit analysisReady(index);
  } else {
    emit analysisFailed(index, QString::fromStdString(error));
  }
}

}  // namespace hv::studio
