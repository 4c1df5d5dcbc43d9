// The studio's document: opening, stepping, models, analyses and the selection.
#include "hv/widgets/StudioDocument.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/InstalledData.h"
#include "hv/core/JointLayout.h"
#include "hv/core/PipelineOptions.h"
#include "hv/io/AnalysisFile.h"
#include "hv/widgets/AnalysisCache.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/BackgroundTask.h"
#include "hv/widgets/FrameAnalysisQueue.h"
#include "hv/widgets/RecordingSweep.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <thread>

namespace hv::widgets {

StudioDocument::StudioDocument(QObject* parent)
    : QObject(parent),
      store_(std::make_unique<AnalysisStore>()),
      secondRun_(std::make_unique<AnalysisStore>()),
      queue_(new FrameAnalysisQueue(store_.get(), this)),
      sweep_(new RecordingSweep(store_.get(), this)),
      annotations_(new AnnotationDocument(this)),
      cacheTimer_(new QTimer(this)) {
  // Frames are written to the cache a moment after they are kept, at most that often while a sweep runs.
  cacheTimer_->setSingleShot(true);
  cacheTimer_->setInterval(1500);
  connect(cacheTimer_, &QTimer::timeout, this, &StudioDocument::writeCacheInBackground);
  // A frame newly kept changes the errors the timeline and the metrics show, as the sweep's do.
  auto kept = [this] {
    if (store_->revision() == storeRevisionSeen_) return;
    storeRevisionSeen_ = store_->revision();
    scheduleCacheWrite();
    emit sweepChanged();
  };
  connect(queue_, &FrameAnalysisQueue::analysisReady, this, &StudioDocument::analysisReady);
  connect(queue_, &FrameAnalysisQueue::analysisFailed, this, &StudioDocument::analysisFailed);
  connect(queue_, &FrameAnalysisQueue::analysisReady, this, kept);
  connect(queue_, &FrameAnalysisQueue::analysisFailed, this, kept);
  connect(queue_, &FrameAnalysisQueue::busyChanged, this, &StudioDocument::analysingChanged);
  connect(sweep_, &RecordingSweep::progress, this, &StudioDocument::sweepChanged);
  connect(sweep_, &RecordingSweep::finished, this, &StudioDocument::sweepChanged);
  connect(sweep_, &RecordingSweep::progress, this, &StudioDocument::scheduleCacheWrite);
  connect(sweep_, &RecordingSweep::finished, this, &StudioDocument::writeCacheInBackground);
  connect(sweep_, &RecordingSweep::finished, this,
          [this] { queue_->setCpuThreads(static_cast<int>(std::thread::hardware_concurrency()) - 1); });
}

StudioDocument::~StudioDocument() {
  // Their workers use the stores, which go before the QObject children do.
  sweep_->clear();
  delete reselectTask_;
  reselectTask_ = nullptr;
  delete cacheTask_;
  cacheTask_ = nullptr;
  // A store mostly read from a large results file is not copied into the cache at the last moment.
  if (store_->revision() != cacheRevisionWritten_ && store_->fileFrameCount() <= AnalysisStore::kSlowSummary)
    writeCacheNow();
}

int StudioDocument::frameCount() const { return recording_ ? recording_->frameCount() : 0; }

void StudioDocument::open(const QString& path) {
  if (!bundle_) loadDefaultModel();  // the annotations and the analyses need the model's joint layout
  std::shared_ptr<const RecordingSource> recording = openRecording(path.toStdString());
  DepthFrame first = recording->frame(0);
  if (cacheTimer_->isActive() || cacheTask_) writeCacheNow();  // the previous recording's last frames
  sweep_->clear();
  delete reselectTask_;
  reselectTask_ = nullptr;
  recordingKey_ = AnalysisCache::recordingKey(*recording);
  recording_ = std::move(recording);
  frame_ = std::move(first);
  frameIndex_ = 0;
  path_ = path;
  pickedView_ = -1;
  comparisons_.clear();  // they were scored against another recording
  secondRunComparison_ = -1;
  secondRun_->reset(0);
  secondRunSource_.clear();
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
  emit secondRunChanged();
  emit frameChanged(frameIndex_);
  queue_->request(frameIndex_, &*frame_);
}

void StudioDocument::showFrame(int index) {
  if (!recording_) return;
  index = std::clamp(index, 0, recording_->frameCount() - 1);
  if (std::optional<DepthFrame> prepared = queue_->takePrepared(index))
    frame_ = std::move(prepared);  // read, and its views drawn, while the previous frame was painted
  else
    frame_ = recording_->frame(index);
  frameIndex_ = index;
  emit frameChanged(index);
  queue_->request(index, &*frame_);
}

void StudioDocument::prepareFrame(int index) {
  if (recording_) queue_->prepare(index);
}

void StudioDocument::analyseFrame(int index) {
  if (recording_ && index >= 0 && index < frameCount()) queue_->request(index);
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
  const std::string directory = InstalledData::bundledModelDirectory();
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
  if (cacheTimer_->isActive() || cacheTask_) writeCacheNow();  // a write under way is finished here
  sweep_->clear();
  bundle_ = std::move(bundle);
  modelKey_ = AnalysisCache::modelKey(*bundle_);
  // The command line's set-up for the fastest device (on CUDA: fp16, channels-last, fused convolutions).
  pipeline_ = std::make_shared<Pipeline>(bundle_, PipelineOptions::fastest(fastestDevice()));
  // The networks take all cores but one: the GUI thread keeps one, so the window stays responsive.
  Pipeline::setCpuThreads(static_cast<int>(std::thread::hardware_concurrency()) - 1);
  queue_->setCpuThreads(static_cast<int>(std::thread::hardware_concurrency()) - 1);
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
  delete reselectTask_;
  reselectTask_ = nullptr;
  delete cacheTask_;  // the previous recording's or model's: its file is complete or not written at all
  cacheTask_ = nullptr;
  cacheTimer_->stop();
  store_->reset(frameCount());
  try {
    queue_->reset(pipeline_, recording_);
  } catch (const Error& e) {
    // The locator chosen for the previous recording cannot centre this one (a centre file of another
    // length, gt without labels): the command line's default instead, said.
    queue_->setOptions(RecordingAnalyzerOptions());
    queue_->reset(pipeline_, recording_);
    emit problem(tr("The crops are centred on the ground truth where labelled again: %1").arg(e.what()));
  }
  analysisSource_ = tr("analysed in the studio");
  loadCache();
  storeRevisionSeen_ = store_->revision();
  cacheRevisionWritten_ = store_->revision();
  reselectIfSlow();
}

void StudioDocument::loadCache() {
  cachePath_ = isOpen() && pipeline_ ? AnalysisCache::pathFor(path_, modelKey_) : QString();
  if (cachePath_.isEmpty()) return;
  AnalysisCache::Loaded loaded = AnalysisCache::load(cachePath_, recordingKey_, modelKey_,
                                                     AnalysisCache::optionsKey(queue_->options()), frameCount());
  if (loaded.file) {
    try {
      store_->attach(loaded.file);
    } catch (const Error& e) {
      store_->reset(frameCount());
      loaded.problem = QCoreApplication::translate("hv::widgets::AnalysisCache",
                                                   "The analysis cache could not be read (%1): it is not used, and is "
                                                   "written anew as frames are analysed. The annotations are not "
                                                   "affected.")
                           .arg(QString::fromStdString(e.what()));
    }
  }
  if (!loaded.problem.isEmpty()) emit problem(loaded.problem);
  if (store_->keptCount() > 0) analysisSource_ = tr("analysed in the studio (cache: %1)").arg(cachePath_);
}

StudioDocument::Run StudioDocument::readRun(const QString& path) const {
  if (!isOpen()) throw Error(path.toStdString() + ": open the recording these results are of first");
  const std::string file = path.toStdString();
  const ModelBundleInfo& model = bundle().info();
  const CameraIntrinsics camera = recording_->intrinsics();
  auto refuse = [&](const std::string& why) { throw Error(file + ": " + why); };
  auto check = [&](const std::string& recording, const std::string& layout, const CameraIntrinsics& c) {
    if (recording != recording_->name())
      refuse("is of recording '" + recording + "', not of the open '" + recording_->name() + "'");
    if (layout != model.jointLayout) refuse("has joint layout " + layout + "; the model's is " + model.jointLayout);
    if (std::abs(c.fx - camera.fx) > 1e-6 || std::abs(c.fy - camera.fy) > 1e-6 || std::abs(c.u0 - camera.u0) > 1e-6 ||
        std::abs(c.v0 - camera.v0) > 1e-6 || c.width != camera.width || c.height != camera.height)
      refuse("was made with another camera than the open recording's");
  };
  Run run;
  if (AnalysisFileReader::isHdf5(file)) {
    run.file = std::make_shared<const AnalysisFileReader>(file);
    const AnalysisFileReader& reader = *run.file;
    const AnalysisFileHeader& h = reader.header();
    check(h.recording, h.jointLayout, h.camera);
    if (h.joints != bundle_->jointCount())
      refuse("holds " + std::to_string(h.joints) + " joints a frame; the model has " +
             std::to_string(bundle_->jointCount()));
    if (h.recordingFrames != frameCount())
      refuse("is of a recording of " + std::to_string(h.recordingFrames) + " frames; the open one has " +
             std::to_string(frameCount()));
    for (int slot = 0; slot < reader.size(); ++slot) {
      const int frame = reader.frameAt(slot);
      if (frame < 0 || frame >= frameCount())
        refuse("holds frame " + std::to_string(frame) + ", beyond the recording's " + std::to_string(frameCount()));
    }
    run.source = tr("%1: model %2, options %3, written %4")
                     .arg(path, QString::fromStdString(h.model), QString::fromStdString(h.options.dump()),
                          QString::fromStdString(h.created));
  } else {
    const FrameResults r = FrameResults::readJson(file);
    check(r.recording, r.jointLayout, r.camera);
    for (const FrameResult& f : r.frames) {
      if (f.frame < 0 || f.frame >= frameCount())
        refuse("holds frame " + std::to_string(f.frame) + ", beyond the recording's " + std::to_string(frameCount()));
      std::optional<Eigen::MatrixX3d> truth;
      if (f.ok()) {
        const DepthFrame d = recording_->frame(f.frame);
        if (d.groundTruthXyzMm && d.layoutName == model.jointLayout) truth = *d.groundTruthXyzMm;
      }
      run.frames.push_back(AnalysedFrame::fromResult(f, camera, model.cubeMm, std::move(truth)));
    }
    run.source = tr("%1: model %2, options %3")
                     .arg(path, QString::fromStdString(r.model), QString::fromStdString(r.options.dump()));
  }
  return run;
}

void StudioDocument::openResults(const QString& path) {
  Run run = readRun(path);
  if (run.file) store_->attach(run.file);
  for (AnalysedFrame& f : run.frames) store_->put(std::move(f));
  analysisSource_ = run.source;
  queue_->reset(pipeline_, recording_);  // the current frame's views follow the opened numbers
  storeRevisionSeen_ = store_->revision();
  scheduleCacheWrite();
  reselectIfSlow();
  emit sweepChanged();
  emit frameChanged(frameIndex_);
  queue_->request(frameIndex_, &*frame_);
}

void StudioDocument::openSecondRun(const QString& path) {
  Run run = readRun(path);
  auto next = std::make_unique<AnalysisStore>();
  next->reset(frameCount());
  if (run.file) next->attach(run.file);  // may throw: the run open stays
  for (AnalysedFrame& f : run.frames) next->put(std::move(f));
  delete reselectTask_;  // it may be selecting the previous second run's frames
  reselectTask_ = nullptr;
  secondRun_ = std::move(next);
  secondRunSource_ = run.source;
  reselectIfSlow();
  refreshSecondRunComparison();
  emit secondRunChanged();
}

void StudioDocument::closeSecondRun() {
  if (!hasSecondRun()) return;
  delete reselectTask_;
  reselectTask_ = nullptr;
  secondRun_->reset(0);
  secondRunSource_.clear();
  reselectIfSlow();
  refreshSecondRunComparison();
  emit secondRunChanged();
}

// The second run's metrics under the current options, among the comparisons the charts draw beside ours.
void StudioDocument::refreshSecondRunComparison() {
  if (secondRunComparison_ >= 0 && secondRunComparison_ < static_cast<int>(comparisons_.size()))
    comparisons_.erase(comparisons_.begin() + secondRunComparison_);
  secondRunComparison_ = -1;
  if (hasSecondRun()) {
    if (std::optional<MethodEvaluation> e = secondRun_->evaluation(options_, tr("second run").toStdString())) {
      comparisons_.push_back(std::move(*e));
      secondRunComparison_ = static_cast<int>(comparisons_.size()) - 1;
    }
  }
  emit comparisonsChanged();
}

std::optional<Estimate> StudioDocument::secondRunEstimate() const {
  if (!isOpen() || !hasSecondRun()) return std::nullopt;
  const std::shared_ptr<const AnalysedFrame> a = secondRun_->get(frameIndex_);
  if (!a || !a->ok()) return std::nullopt;
  try {
    return select(a->analysis, options_);
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::vector<double> StudioDocument::runDifferences(const SelectionOptions& options) const {
  if (!hasSecondRun()) return std::vector<double>(static_cast<size_t>(frameCount()), std::nan(""));
  return store_->differences(*secondRun_, options);
}

void StudioDocument::scheduleCacheWrite() {
  if (!cachePath_.isEmpty() && !cacheTimer_->isActive()) cacheTimer_->start();
}

void StudioDocument::writeCacheNow() {
  cacheTimer_->stop();
  delete cacheTask_;  // cancelled: what it wrote is not in place, and the frames now are written below
  cacheTask_ = nullptr;
  if (cachePath_.isEmpty() || !isOpen() || store_->revision() == cacheRevisionWritten_) return;
  const long revision = store_->revision();
  const AnalysisStore::Snapshot frames = store_->snapshot();
  if (frames.keptCount() == 0) return;
  try {
    FrameResults header = RecordingAnalyzer(*pipeline_, *recording_, queue_->options()).header();
    header.options["studio"] = AnalysisCache::optionsKey(queue_->options()).toStdString();
    AnalysisCache::write(cachePath_, frames, header, frameCount(), bundle_->jointCount(), recordingKey_, modelKey_);
    cacheRevisionWritten_ = revision;
  } catch (const Error& e) {
    emit problem(tr("The analysis cache could not be written (the analyses stay in memory): %1")
                     .arg(QString::fromStdString(e.what())));
    cachePath_.clear();  // said once, not after every frame
  }
}

// The same write on a worker, so that a large store (an opened results file of many frames) does not stop
// the window; one at a time, the frames kept meanwhile written by the next.
void StudioDocument::writeCacheInBackground() {
  cacheTimer_->stop();
  if (cachePath_.isEmpty() || !isOpen() || store_->revision() == cacheRevisionWritten_) return;
  if (cacheTask_) {
    cacheTimer_->start();  // after the running one
    return;
  }
  const long revision = store_->revision();
  auto frames = std::make_shared<const AnalysisStore::Snapshot>(store_->snapshot());
  if (frames->keptCount() == 0) return;
  FrameResults header = RecordingAnalyzer(*pipeline_, *recording_, queue_->options()).header();
  header.options["studio"] = AnalysisCache::optionsKey(queue_->options()).toStdString();
  auto work = [frames, header, path = cachePath_, recordingFrames = frameCount(), joints = bundle_->jointCount(),
               recordingKey = recordingKey_, modelKey = modelKey_](TaskProgress& progress) {
    AnalysisCache::write(path, *frames, header, recordingFrames, joints, recordingKey, modelKey, &progress);
  };
  cacheTask_ = BackgroundTask::start(QString(), work, nullptr, this);
  connect(cacheTask_, &BackgroundTask::finished, this,
          [this, revision, task = cacheTask_](const QString& error, bool cancelled) {
            if (task != cacheTask_) return;
            cacheTask_->deleteLater();
            cacheTask_ = nullptr;
            if (!error.isEmpty()) {
              emit problem(tr("The analysis cache could not be written (the analyses stay in memory): %1").arg(error));
              cachePath_.clear();
            } else if (!cancelled) {
              cacheRevisionWritten_ = revision;
              if (store_->revision() != revision) scheduleCacheWrite();
            }
          });
}

std::optional<std::pair<int, int>> StudioDocument::reselection() const {
  if (!reselectTask_ || !reselectTask_->running()) return std::nullopt;
  return std::make_pair(reselectTask_->progress().done(), reselectTask_->progress().total());
}

void StudioDocument::reselectIfSlow() {
  const bool ours = !store_->summarised(options_) && store_->summaryIsSlow();
  const bool theirs = hasSecondRun() && !secondRun_->summarised(options_) && secondRun_->summaryIsSlow();
  delete reselectTask_;  // for options no longer asked for
  reselectTask_ = nullptr;
  if (!ours && !theirs) return;
  AnalysisStore* store = store_.get();
  AnalysisStore* second = secondRun_.get();
  auto work = [store, second, ours, theirs, options = options_](TaskProgress& progress) {
    if (ours) store->summarise(options, &progress);
    if (theirs && !progress.cancelled()) second->summarise(options, &progress);
  };
  reselectTask_ = BackgroundTask::start(QString(), work, nullptr, this);
  connect(reselectTask_, &BackgroundTask::progressed, this, &StudioDocument::sweepChanged);
  connect(reselectTask_, &BackgroundTask::finished, this, [this, task = reselectTask_](const QString&, bool cancelled) {
    if (task != reselectTask_) return;
    reselectTask_->deleteLater();
    reselectTask_ = nullptr;
    if (cancelled) return;
    if (hasSecondRun()) {
      refreshSecondRunComparison();
      emit secondRunChanged();
    }
    emit sweepChanged();
  });
}

const RecordingAnalyzerOptions& StudioDocument::analyzerOptions() const { return queue_->options(); }

void StudioDocument::reseedHand(int u, int v) {
  if (isOpen()) queue_->reseed(frameIndex_, u, v, &*frame_);
}

bool StudioDocument::handSeeded(int index) const { return queue_->seeded(index); }

void StudioDocument::setLocator(const std::string& name) {
  RecordingAnalyzerOptions options = queue_->options();
  options.setLocator(name);
  // Checked before anything changes: the analyzer reads the centre file and refuses gt without labels.
  if (isOpen() && pipeline_) RecordingAnalyzer(*pipeline_, *recording_, options);
  if (cacheTimer_->isActive() || cacheTask_) writeCacheNow();
  queue_->setOptions(options);
  restartAnalyses();
  emit sweepChanged();
  if (isOpen()) {
    emit frameChanged(frameIndex_);
    queue_->request(frameIndex_, &*frame_);
  }
}

QString StudioDocument::modelDescription() const {
  if (!bundle_) return tr("no model");
  const ModelBundleInfo& i = bundle_->info();
  QString text = QString::fromStdString(i.name) + " (" + QString::fromStdString(i.backbone) + ")";
  if (i.randomWeights) text += tr(" \u2014 RANDOM, UNTRAINED WEIGHTS: the poses mean nothing");
  return text;
}

const FrameAnalysis* StudioDocument::analysis(int index) const { return queue_->analysis(index); }

QString StudioDocument::analysisFailure(int index) const { return queue_->failure(index); }

bool StudioDocument::analysed(int index) const { return store_->has(index); }

bool StudioDocument::analysing() const { return queue_->busy(); }

int StudioDocument::analysingFrame() const { return queue_->running(); }

void StudioDocument::analyseAllFrames() {
  if (!isOpen()) return;
  sweep_->start(pipeline_, recording_, queue_->options());
  // The frame shown meanwhile gets what the sweep leaves (a thread at least).
  const int usable = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  queue_->setCpuThreads(usable - sweep_->workers() * sweep_->threadsPerWorker());
  emit sweepChanged();
}

void StudioDocument::cancelAnalyseAll() { sweep_->cancel(); }

void StudioDocument::setSelectionOptions(const SelectionOptions& options) {
  options_ = options;
  reselectIfSlow();
  if (hasSecondRun()) refreshSecondRunComparison();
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
