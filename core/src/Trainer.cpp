// The two training stages on LibTorch (CPU or CUDA): the schedule, the steps, held-out evaluation and the
// bundle's record of the run. Batching, the forward pass, the losses, checkpoints and the log are in train/.
#include "hv/core/Trainer.h"

#include "SeedMix.h"
#include "TensorFusion.h"
#include "ViewBatchMath.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Version.h"
#include "hv/core/VirtualCameraRig.h"
#include "nn/Adam.h"
#include "nn/ModelNetworks.h"
#include "train/TrainingBatch.h"
#include "train/TrainingCheckpoint.h"
#include "train/TrainingForward.h"
#include "train/TrainingLog.h"
#include "train/TrainingLoss.h"

#include <torch/torch.h>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

namespace hv {
namespace {

constexpr int kViews = VirtualCameraRig::kGridViews;
constexpr const char* kLogFile = "training_log.csv";

}  // namespace

std::string trainingStageName(TrainingStage stage) { return stage == TrainingStage::Teacher ? "teacher" : "student"; }

TrainingStage trainingStageFromName(const std::string& name) {
  if (name == "teacher") return TrainingStage::Teacher;
  if (name == "student") return TrainingStage::Student;
  throw Error("unknown training stage '" + name + "' (known: teacher, student)");
}

void TrainingOptions::validate() const {
  if (steps < 1) throw Error("training needs at least one step");
  if (batchFrames < 0) throw Error("the batch size must be positive");
  if (!(learningRate > 0)) throw Error("the learning rate must be positive");
  if (!(gamma > 0 && gamma <= 1)) throw Error("the learning-rate decay must lie in (0, 1]");
  if (decayEverySteps < 1) throw Error("the decay interval must be at least one step");
  if (selectViews < 1 || selectViews > kViews) throw Error("the selected views must number 1 to 25");
  if (!(dropout >= 0 && dropout < 1)) throw Error("dropout must lie in [0, 1)");
  if (maxSeconds < 0) throw Error("the time limit must not be negative");
  if (augmentation.scaleMin <= 0 || augmentation.scaleMax < augmentation.scaleMin) throw Error("invalid scale range");
}

struct Trainer::Impl {
  std::shared_ptr<ModelBundle> bundle;
  nn::ModelNetworks& nets;
  TrainingOptions options;
  std::string outDir;
  torch::Device device;
  TrainingBatcher batcher;
  TrainingCheckpoint checkpoint;
  TrainingLog log;
  std::unique_ptr<nn::Adam> adam;
  int step = 0;
  double elapsedBefore = 0;  // seconds trained before a resume
  int batch = 0;
  std::vector<std::vector<float>> teacherLogitCache;  // stage 2: the frozen teacher's targets per frame
  const TrainingSet* cachedSet = nullptr;

  Impl(std::shared_ptr<ModelBundle> b, TrainingOptions o, std::string out)
      : bundle(std::move(b)),
        nets(bundle->networks()),
        options(std::move(o)),
        outDir(std::move(out)),
        device(options.device == Device::Cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU)),
        batcher(options.augmentation, nets.a2j->jointCount(), device),
        checkpoint(nets, options.stage, outDir),
        log(FileSystem::join(outDir, kLogFile), options.stage) {}

  bool teacherStage() const { return options.stage == TrainingStage::Teacher; }
  bool autocast() const { return options.mixedPrecision && device.is_cuda(); }

  void setModes(bool training) {
    if (teacherStage()) {
      nets.a2j->train(training);
      nets.teacher->train(training);
    } else {
      nets.a2j->eval();
      nets.teacher->eval();
      nets.student->train(training);
    }
  }

  // The frozen teacher's 25 logits for each frame of the batch, computed once per frame (no augmentation
  // reaches them, so they never change).
  torch::Tensor teacherTargets(const TrainingSet& set, const std::vector<int>& frames) {
    if (cachedSet != &set) {
      teacherLogitCache.assign(set.size(), {});
      cachedSet = &set;
    }
    std::vector<int> missing;
    for (int f : frames) {
      if (teacherLogitCache[static_cast<size_t>(f)].empty()) missing.push_back(f);
    }
    if (!missing.empty()) {
      torch::NoGradGuard noGrad;
      const TrainingForward fw = forwardViews(nets, batcher.make(set, missing, false, 0), autocast());
      const torch::Tensor cpu = fw.logits.to(torch::kCPU).contiguous();
      for (size_t k = 0; k < missing.size(); ++k) {
        const float* p = cpu[static_cast<std::int64_t>(k)].data_ptr<float>();
        teacherLogitCache[static_cast<size_t>(missing[k])].assign(p, p + kViews);
      }
    }
    torch::Tensor t = torch::empty({static_cast<std::int64_t>(frames.size()), kViews}, torch::kFloat);
    for (size_t k = 0; k < frames.size(); ++k) {
      std::memcpy(t[static_cast<std::int64_t>(k)].data_ptr<float>(),
                  teacherLogitCache[static_cast<size_t>(frames[k])].data(), sizeof(float) * kViews);
    }
    return t.to(device);
  }

  double learningRateAt(int s) const {
    return options.learningRate * std::pow(options.gamma, s / options.decayEverySteps);
  }

  // What keepBest minimises: the error of the selection this stage trains.
  double stageError(const HeldOutErrors& h) const { return teacherStage() ? h.selectMm : h.lightMm; }

  // The bundle's record of this run: where its weights came from and, with held-out frames, how good they are.
  void recordRun(const TrainingSet& train, double wallTimeS, const HeldOutErrors* heldOut, int bestStep) const {
    ModelBundleInfo info = bundle->info();
    info.randomWeights = false;
    const Json source = {{"trainer", "handview train"},
                         {"stage", trainingStageName(options.stage)},
                         {"steps", step},
                         {"batch_frames", batch},
                         {"device", deviceName(options.device)},
                         {"training_frames", static_cast<int>(train.size())},
                         {"wall_time_s", wallTimeS}};
    if (!info.source.is_object()) info.source = Json::object();
    info.source[trainingStageName(options.stage)] = source;
    if (heldOut) {
      const HeldOutErrors& last = *heldOut;
      Json& metrics = info.metrics;
      if (!metrics.is_object()) metrics = Json::object();
      metrics["heldout_frames"] = last.frames;
      metrics["heldout_select" + std::to_string(options.selectViews) + "_mm"] = last.selectMm;
      metrics["heldout_centre_view_mm"] = last.centreMm;
      metrics["heldout_uniform25_mean_mm"] = last.uniformMm;
      if (std::isfinite(last.lightMm)) {
        metrics["heldout_light" + std::to_string(options.selectViews) + "_mm"] = last.lightMm;
      }
      if (options.keepBest && bestStep >= 0) metrics["heldout_best_step"] = bestStep;
    }
    bundle->setInfo(info);
  }
};

Trainer::Trainer(std::shared_ptr<ModelBundle> bundle, TrainingOptions options, std::string outDir) {
  if (!bundle) throw Error("the trainer needs a model bundle");
  options.validate();
  if (options.device == Device::Cuda && !cudaUsable()) {
    throw Error("CUDA was asked for, but this build or machine has no usable GPU (use --device cpu)");
  }
  if (options.stage == TrainingStage::Student && !bundle->networks().student) {
    throw Error("the student stage needs a bundle with a student network");
  }
  impl_ = std::make_unique<Impl>(std::move(bundle), std::move(options), std::move(outDir));
  Impl& m = *impl_;
  m.batch = m.options.batchFrames > 0 ? m.options.batchFrames : (m.teacherStage() ? 10 : 32);
  m.nets.a2j->setDropout(m.teacherStage() ? m.options.dropout : 0.0);
  m.nets.teacher->setDropout(m.teacherStage() ? m.options.dropout : 0.0);
  if (m.nets.student) m.nets.student->setDropout(m.options.dropout);
  m.nets.a2j->to(m.device);
  m.nets.teacher->to(m.device);
  if (m.nets.student) m.nets.student->to(m.device);
  if (m.device.is_cuda()) at::globalContext().setBenchmarkCuDNN(true);
  for (auto& [name, p] : m.checkpoint.trainedParameters()) p.set_requires_grad(true);
  m.adam = std::make_unique<nn::Adam>(m.checkpoint.trainedParameters(), m.options.learningRate, m.options.weightDecay);
  FileSystem::makeDirectories(m.outDir);
}

Trainer::~Trainer() = default;

int Trainer::step() const { return impl_->step; }
const ModelBundle& Trainer::bundle() const { return *impl_->bundle; }

void Trainer::saveCheckpoint() const {
  const Impl& m = *impl_;
  m.checkpoint.save(m.step, m.elapsedBefore, m.bundle->info().backbone, *m.adam);
}

int Trainer::resume() {
  Impl& m = *impl_;
  const auto resumed = m.checkpoint.resume(*m.adam, m.bundle->info().backbone, m.device);
  if (!resumed) return 0;
  std::tie(m.step, m.elapsedBefore) = *resumed;
  m.log.trim(m.step);
  return m.step;
}

TrainingProgress Trainer::trainStep(const TrainingSet& set, const std::vector<int>& frames) {
  Impl& m = *impl_;
  if (frames.empty()) throw Error("a training step needs at least one frame");
  const std::uint64_t seed = mixSeed(m.options.seed, 0x100000000ull + static_cast<std::uint64_t>(m.step));
  torch::manual_seed(seed);  // dropout: the same masks when a resumed run replays a step
  m.setModes(true);
  m.adam->setLearningRate(m.learningRateAt(m.step));
  m.adam->zeroGrad();
  TrainingProgress p;
  torch::Tensor loss;
  if (m.teacherStage()) {
    const TrainingBatch b = m.batcher.make(set, frames, m.options.augmentation.any(), seed);
    const TeacherStageLoss l = teacherStageLoss(forwardViews(m.nets, b, m.autocast()), b, m.options.selectViews);
    loss = l.total;
    p.lossA2J = l.a2j.item<double>();
    p.lossJoint = l.joint.item<double>();
  } else {
    const torch::Tensor targets = m.teacherTargets(set, frames);
    const TrainingBatch b = m.batcher.make(set, frames, m.options.augmentation.depthSigmaMm > 0, seed);
    loss = studentStageLoss(studentLogits(m.nets, b.crops, m.autocast()), targets);
  }
  if (!std::isfinite(loss.item<double>())) {
    throw Error("training diverged at step " + std::to_string(m.step) +
                " (loss is not finite): lower the learning rate");
  }
  loss.backward();
  m.adam->step();
  p.loss = loss.item<double>();
  p.learningRate = m.adam->learningRate();
  ++m.step;
  p.step = m.step;
  p.steps = m.options.steps;
  return p;
}

HeldOutErrors Trainer::evaluate(const TrainingSet& set, int maxFrames) const {
  Impl& m = *impl_;
  HeldOutErrors e;
  e.frames = std::min<int>(maxFrames, static_cast<int>(set.size()));
  if (e.frames == 0) return e;
  torch::NoGradGuard noGrad;
  m.setModes(false);
  double select = 0, light = 0, centre = 0, uniform = 0;
  const int chunk = m.device.is_cuda() ? 16 : 2;
  for (int first = 0; first < e.frames; first += chunk) {
    std::vector<int> frames;
    for (int f = first; f < std::min(e.frames, first + chunk); ++f) frames.push_back(f);
    const TrainingBatch b = m.batcher.make(set, frames, false, 0);
    const TrainingForward fw = forwardViews(m.nets, b, m.autocast());
    select +=
        batch::meanJointError(batch::fuseTopK(fw.logits, fw.xyz, m.options.selectViews), b.gtXyz).sum().item<double>();
    centre += batch::meanJointError(fw.xyz.select(1, VirtualCameraRig::kOriginalView), b.gtXyz).sum().item<double>();
    uniform += batch::meanJointError(fw.xyz.mean(1), b.gtXyz).sum().item<double>();
    if (m.nets.student) {
      const torch::Tensor fused =
          batch::fuseTopK(studentLogits(m.nets, b.crops, m.autocast()), fw.xyz, m.options.selectViews);
      light += batch::meanJointError(fused, b.gtXyz).sum().item<double>();
    }
  }
  e.selectMm = select / e.frames;
  e.centreMm = centre / e.frames;
  e.uniformMm = uniform / e.frames;
  e.lightMm = m.nets.student ? light / e.frames : std::numeric_limits<double>::quiet_NaN();
  return e;
}

void Trainer::run(const TrainingSet& train, const TrainingSet* heldOut,
                  const std::function<void(const TrainingProgress&)>& progress) {
  Impl& m = *impl_;
  if (train.empty()) throw Error("the training set is empty");
  if (train.layoutName() != m.bundle->info().jointLayout) {
    throw Error("the training frames use the " + train.layoutName() + " layout, the model " +
                m.bundle->info().jointLayout);
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return m.elapsedBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const int firstStep = m.step;
  HeldOutErrors last;
  bool haveHeldOut = false;
  // A fresh run starts its own record; a resumed one continues the record of the run it resumes.
  auto [bestStep, best] =
      m.options.keepBest && m.step > 0 ? m.checkpoint.readBest() : std::pair<int, HeldOutErrors>{-1, {}};
  while (m.step < m.options.steps) {
    TrainingProgress p =
        trainStep(train, TrainingBatcher::framesForStep(m.step, train.size(), m.batch, m.options.seed));
    p.elapsedS = elapsed();
    p.framesPerS = (p.step - firstStep) * static_cast<double>(m.batch) / std::max(1e-9, p.elapsedS - m.elapsedBefore);
    const bool outOfTime = m.options.maxSeconds > 0 && p.elapsedS - m.elapsedBefore >= m.options.maxSeconds;
    const bool finalStep = m.step == m.options.steps || outOfTime;
    if (heldOut && !heldOut->empty() && (finalStep || (m.options.evalEvery > 0 && m.step % m.options.evalEvery == 0))) {
      last = evaluate(*heldOut, m.options.evalFrames);
      haveHeldOut = true;
      p.evaluated = true;
      p.heldOut = last;
      const double error = m.stageError(last);
      if (m.options.keepBest && std::isfinite(error) && (bestStep < 0 || error < m.stageError(best))) {
        m.checkpoint.saveBest(m.step, last);
        bestStep = m.step;
        best = last;
      }
    }
    m.log.append(p);
    if (finalStep || (m.options.checkpointEvery > 0 && m.step % m.options.checkpointEvery == 0)) {
      const double before = m.elapsedBefore;
      m.elapsedBefore = p.elapsedS;
      saveCheckpoint();
      m.elapsedBefore = before;
    }
    if (progress) progress(p);
    if (outOfTime) break;
  }
  m.setModes(false);
  if (m.options.keepBest && bestStep >= 0 && bestStep != m.step) {
    m.checkpoint.loadBest();
    last = best;
  }
  m.recordRun(train, elapsed(), haveHeldOut ? &last : nullptr, bestStep);
  m.bundle->save(m.outDir, true);
}

}  // namespace hv
