// The studio's document: opening, stepping, models, analyses and the selection.
#include "hv/widgets/StudioDocument.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/core/PipelineOptions.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/FrameAnalysisQueue.h"
#include "hv/widgets/RecordingSweep.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <thread>

namespace hv::widgets {

StudioDocument::StudioDocument(QObject* parent)
    : QObject(parent),
      store_(std::make_unique<AnalysisStore>()),
      queue_(new FrameAnalysisQueue(store_.get(), this)),
      sweep_(new RecordingSweep(store_.get(), this)),
      annotations_(new AnnotationDocument(this)) {
  // A frame newly kept changes the errors the timeline and the metrics show, as the sweep's do.
  auto kept = [this] {
    if (store_->revision() == storeRevisionSeen_) return;
    storeRevisionSeen_ = store_->revision();
    emit sweepChanged();
  };
  connect(queue_, &FrameAnalysisQueue::analysisReady, this, &StudioDocument::analysisReady);
  connect(queue_, &FrameAnalysisQueue::analysisFailed, this, &StudioDocument::analysisFailed);
  connect(queue_, &FrameAnalysisQueue::analysisReady, this, kept);
  connect(queue_, &FrameAnalysisQueue::analysisFailed, this, kept);
  connect(queue_, &FrameAnalysisQueue::busyChanged, this, &StudioDocument::analysingChanged);
  connect(sweep_, &RecordingSweep::progress, this, &StudioDocument::sweepChanged);
  connect(sweep_, &RecordingSweep::finished, this, &StudioDocument::sweepChanged);
}

StudioDocument::~StudioDocument() {
  sweep_->clear();  // its workers write into the store, which goes before the QObject children do
}

int StudioDocument::frameCount() const { return recording_ ? recording_->frameCount() : 0; }

void StudioDocument::open(const QString& path) {
  if (!bundle_) loadDefaultModel();  // the annotations and the analyses need the model's joint layout
  std::shared_ptr<const RecordingSource> recording = openRecording(path.toStdString());
  DepthFrame first = recording->frame(0);
  sweep_->clear();
  recording_ = std::move(recording);
  frame_ = std::move(first);
  frameIndex_ = 0;
  path_ = path;
  pickedView_ = -1;
  comparisons_.clear();  // they were scored against another recording
  try {
    annotations_->open(path, frameCount(), bundle().info().jointLayout);
  } catch (const Error& e) {
    emit problem(tr("The annotations could not be read (they start empty; the file is kept): %1")
                     .arg(QString::fromStdString(e.what())));
  }
  restartAnalyses();
  emit recordingOpened();
  emit sweepChanged();
  emit comparisonsChanged();
  emit frameChanged(frameIndex_);
  queue_->request(frameIndex_, &*frame_);
}

void StudioDocument::showFrame(int index) {
  if (!recording_) return;
  index = std::clamp(index, 0, recording_->frameCount() - 1);
  frame_ = recording_->frame(index);
  frameIndex_ = index;
  emit frameChanged(index);
  queue_->request(index, &*frame_);
}

void StudioDocument::goToFrame(int index) {
  try {
    showFrame(index);
  } catch (const Error& e) {
    emit problem(QString::fromStdString(e.what()));
  }
}

std::optional<Eigen::MatrixX3d> StudioDocument::groundTruth() const {
  if (!isOpen() || !frame_->groundTruthXyzMm || frame_->layoutName != bundle().info().jointLayout) return std::nullopt;
  return *frame_->groundTruthXyzMm;
}

void StudioDocument::loadDefaultModel() {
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

void StudioDocument::loadModel(const QString& directory) { setBundle(ModelBundle::load(directory.toStdString())); }

void StudioDocument::setBundle(std::shared_ptr<ModelBundle> bundle) {
  sweep_->clear();
  bundle_ = std::move(bundle);
  // The command line's set-up for the fastest device (on CUDA: fp16, channels-last, fused convolutions).
  pipeline_ = std::make_shared<Pipeline>(bundle_, PipelineOptions::fastest(fastestDevice()));
  // The networks take all cores but one: the GUI thread keeps one, so the window stays responsive.
  Pipeline::setCpuThreads(static_cast<int>(std::thread::hardware_concurrency()) - 1);
  restartAnalyses();
  emit modelChanged();
  emit sweepChanged();
  if (isOpen()) {
    emit frameChanged(frameIndex_);
    queue_->request(frameIndex_, &*frame_);
  }
}

void StudioDocument::restartAnalyses() {
  sweep_->clear();
  store_->reset(frameCount());
  storeRevisionSeen_ = store_->revision();
  queue_->reset(pipeline_, recording_);
}

const RecordingAnalyzerOptions& StudioDocument::analyzerOptions() const { return queue_->options(); }

QString StudioDocument::modelDescription() const {
  if (!bundle_) return tr("no model");
  const ModelBundleInfo& i = bundle_->info();
  QString text = QString::fromStdString(i.name) + " (" + QString::fromStdString(i.backbone) + ")";
  if (i.randomWeights) text += tr(" \u2014 RANDOM, UNTRAINED WEIGHTS: the poses mean nothing");
  return text;
}

const FrameAnalysis* StudioDocument::analysis(int index) const { return queue_->analysis(index); }

QString StudioDocument::analysisFailure(int index) const { return queue_->failure(index); }

bool StudioDocument::analysing() const { return queue_->busy(); }

void StudioDocument::analyseAllFrames() {
  if (!isOpen()) return;
  sweep_->start(pipeline_, recording_, queue_->options());
  emit sweepChanged();
}

void StudioDocument::cancelAnalyseAll() { sweep_->cancel(); }

void StudioDocument::setSelectionOptions(const SelectionOptions& options) {
  options_ = options;
  emit selectionChanged();
}

void StudioDocument::setCompareMode(bool on) {
  if (compare_ == on) return;
  compare_ = on;
  emit selectionChanged();
}

void StudioDocument::setPickedView(int view) {
  pickedView_ = view;
  emit selectionChanged();
}

std::optional<Estimate> StudioDocument::currentEstimate() const {
  const FrameAnalysis* a = currentAnalysis();
  if (!a) return std::nullopt;
  try {
    return select(*a, options_);
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::vector<double> StudioDocument::confidences(const FrameAnalysis& a, const SelectionOptions& options) {
  const std::vector<double>& logits =
      options.selector == Selector::Student && !a.studentLogits.empty() ? a.studentLogits : a.teacherLogits;
  std::vector<int> all(logits.size());
  std::iota(all.begin(), all.end(), 0);
  return softmaxOver(logits, all);
}

void StudioDocument::addComparison(MethodEvaluation comparison) {
  comparisons_.push_back(std::move(comparison));
  emit comparisonsChanged();
}

}  // namespace hv::widgets
