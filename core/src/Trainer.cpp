// The two training stages on LibTorch (CPU or CUDA), with the official losses and schedule.
#include "hv/core/Trainer.h"

#include "SafetensorsFile.h"
#include "ViewBatchRenderer.h"
#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Version.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/VirtualCameraRig.h"
#include "nn/Adam.h"
#include "nn/ModelNetworks.h"
#include "nn/ModuleWeights.h"

#include "AutocastScope.h"
#include "SeedMix.h"
#include "TensorFusion.h"
#include "ViewBatchMath.h"

#include <Eigen/Geometry>
#include <cstring>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <torch/torch.h>

namespace hv {
namespace {

constexpr int kViews = VirtualCameraRig::kGridViews;
constexpr const char* kCheckpointFile = "checkpoint.safetensors";
constexpr const char* kLogFile = "training_log.csv";
constexpr const char* kBestFile = "best.safetensors";
constexpr const char* kLogHeader =
    "step,stage,learning_rate,loss,loss_a2j,loss_joint,frames_per_s,elapsed_s,heldout_frames,heldout_select_mm,"
    "heldout_light_mm,heldout_centre_mm,heldout_uniform_mm";

std::vector<std::pair<std::string, torch::Tensor>> parametersOf(const torch::nn::Module& module, const std::string& prefix) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& item : module.named_parameters(true)) out.emplace_back(prefix + item.key(), item.value());
  return out;
}

// One batch on the device. `geometry` maps joints between the views and the camera; `renderParams` are
// the same parameters in doubles, with any augmentation folded into the rotation.
struct Batch {
  std::int64_t frames = 0;
  torch::Tensor crops;         // (B, 176, 176) mm
  batch::ViewBatchGeometry geometry;
  torch::Tensor renderParams;  // (B, V, 19) double
  torch::Tensor gtXyz;         // (B, J, 3) float, original camera (augmented)
};

struct Forward {
  nn::A2JOutput heads;  // (B*V, ...)
  torch::Tensor logits;  // (B, V) teacher logits
  torch::Tensor joints;  // (B, V, J, 3) crop u, v, normalised depth
  torch::Tensor xyz;     // (B, V, J, 3) original camera (mm)
};

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A metadata entry that `file` (at `path`) must have to be `what`.
std::string metadataValue(const SafetensorsFile& file, const std::string& key, const std::string& path,
                          const std::string& what) {
  const auto it = file.metadata().find(key);
  if (it == file.metadata().end()) throw Error(path + ": not " + what + " (no '" + key + "')");
  return it->second;
}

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
  VirtualCameraRig rig = VirtualCameraRig::grid25();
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
        device(options.device == Device::Cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU)) {}

  bool teacherStage() const { return options.stage == TrainingStage::Teacher; }
  bool autocast() const { return options.mixedPrecision && device.is_cuda(); }
  std::int64_t joints() const { return nets.a2j->jointCount(); }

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

  Batch makeBatch(const TrainingSet& set, const std::vector<int>& frames, bool augment, std::uint64_t seed) const {
    Batch b;
    b.frames = static_cast<std::int64_t>(frames.size());
    const std::int64_t j = joints();
    std::vector<ViewGeometry> geometries;
    torch::Tensor crops = torch::empty({b.frames, HandCrop::kSize, HandCrop::kSize}, torch::kFloat);
    torch::Tensor zc = torch::empty({b.frames}, torch::kFloat), half = torch::empty({b.frames}, torch::kFloat);
    torch::Tensor gt = torch::empty({b.frames, j, 3}, torch::kDouble);
    for (std::int64_t f = 0; f < b.frames; ++f) {
      const TrainingSample& s = set[static_cast<size_t>(frames[f])];
      if (s.xyzMm.rows() != j) throw Error("a training frame has " + std::to_string(s.xyzMm.rows()) + " joints, the model " + std::to_string(j));
      geometries.emplace_back(s.crop, s.intrinsics, rig);
      std::memcpy(crops[f].data_ptr<float>(), s.crop.depthMm.data(), sizeof(float) * s.crop.depthMm.size());
      zc[f] = static_cast<float>(s.crop.centreUvd.z());
      half[f] = static_cast<float>(s.crop.cubeMm.z() / 2);
      double* g = gt.data_ptr<double>() + f * j * 3;
      for (std::int64_t i = 0; i < j; ++i) {
        for (int k = 0; k < 3; ++k) g[i * 3 + k] = s.xyzMm(i, k);
      }
    }
    const torch::Tensor params = ViewBatchRenderer::renderParams(geometries, VirtualCameraRig::uniformSubset(kViews));
    torch::Tensor renderParams = params;
    const TrainingAugmentation& aug = options.augmentation;
    if (augment && (aug.rotationDeg > 0 || aug.scaleMin != 1 || aug.scaleMax != 1)) {
      // The hand turned by A = sigma Rz(theta) about its centre: the views render R_v A, and the targets
      // are those of the turned joints, so prediction and fusion see a consistent, turned hand.
      renderParams = params.clone();
      std::mt19937_64 rng(seed);
      std::uniform_real_distribution<double> angle(-aug.rotationDeg, aug.rotationDeg), scale(aug.scaleMin, aug.scaleMax);
      for (std::int64_t f = 0; f < b.frames; ++f) {
        const Eigen::Matrix3d a =
            scale(rng) * Eigen::AngleAxisd(angle(rng) * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Vector3d c = set[static_cast<size_t>(frames[f])].crop.centreXyzMm;
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> g(gt.data_ptr<double>() + f * j * 3, j, 3);
        g = ((g.rowwise() - c.transpose()) * a.transpose()).rowwise() + c.transpose();
        using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
        for (int v = 0; v < kViews; ++v) {
          Eigen::Map<RowMajor3> r(renderParams.data_ptr<double>() + (f * kViews + v) * 19);
          r = (r * a).eval();
        }
      }
    }
    if (augment && aug.depthSigmaMm > 0) {
      torch::Generator gen = at::detail::createCPUGenerator(seed ^ 0xdeadbeefull);
      crops = torch::where(crops > 0, crops + torch::randn(crops.sizes(), gen) * aug.depthSigmaMm, crops).clamp_min(0);
    }
    b.crops = crops.to(device);
    b.geometry = {params.to(device, torch::kFloat), zc.to(device), half.to(device)};
    b.renderParams = renderParams.to(device);
    b.gtXyz = gt.to(device, torch::kFloat);
    return b;
  }

  // Renders all 25 views, runs A2J on them and the teacher over them.
  Forward forward(const Batch& b) const {
    Forward out;
    const torch::Tensor views = ViewBatchRenderer::render(b.crops, b.renderParams).to(torch::kFloat);  // (B, V, H, W)
    const torch::Tensor input = batch::normalisedViews(views, b.geometry);
    const std::int64_t j = joints();
    {
      AutocastScope scope(autocast(), torch::kBFloat16);
      out.heads = nets.a2j->forward(input);
      out.logits = nets.teacher
                       ->forward(out.heads.classification.view({b.frames, kViews, -1, j}),
                                 out.heads.regression.view({b.frames, kViews, -1, j, 2}),
                                 out.heads.depth.view({b.frames, kViews, -1, j}))
                       .logits.to(torch::kFloat);
    }
    out.joints = out.heads.joints.to(torch::kFloat).view({b.frames, kViews, j, 3});
    out.xyz = batch::cropToOriginal(out.joints, b.geometry);
    return out;
  }

  torch::Tensor studentLogits(const torch::Tensor& crops) const {
    AutocastScope scope(autocast(), torch::kBFloat16);
    return nets.student->forwardCrops(crops).to(torch::kFloat);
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
      const Forward fw = forward(makeBatch(set, missing, false, 0));
      const torch::Tensor cpu = fw.logits.to(torch::kCPU).contiguous();
      for (size_t k = 0; k < missing.size(); ++k) {
        const float* p = cpu[static_cast<std::int64_t>(k)].data_ptr<float>();
        teacherLogitCache[static_cast<size_t>(missing[k])].assign(p, p + kViews);
      }
    }
    torch::Tensor t = torch::empty({static_cast<std::int64_t>(frames.size()), kViews}, torch::kFloat);
    for (size_t k = 0; k < frames.size(); ++k) {
      std::memcpy(t[static_cast<std::int64_t>(k)].data_ptr<float>(), teacherLogitCache[static_cast<size_t>(frames[k])].data(),
                  sizeof(float) * kViews);
    }
    return t.to(device);
  }

  double learningRateAt(int s) const { return options.learningRate * std::pow(options.gamma, s / options.decayEverySteps); }

  // The official feeder: each "epoch" a fresh shuffle, consecutive batches, the incomplete tail dropped.
  std::vector<int> framesForStep(int s, size_t setSize) const {
    const int perEpoch = std::max(1, static_cast<int>(setSize) / batch);
    const int epoch = s / perEpoch, position = s % perEpoch;
    std::vector<int> order(setSize);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(mixSeed(options.seed, static_cast<std::uint64_t>(epoch)));
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<int> frames;
    for (int k = 0; k < batch; ++k) frames.push_back(order[(static_cast<size_t>(position) * batch + k) % setSize]);
    return frames;
  }

  std::string checkpointPath() const { return FileSystem::join(outDir, kCheckpointFile); }
  std::string logPath() const { return FileSystem::join(outDir, kLogFile); }
  std::string bestPath() const { return FileSystem::join(outDir, kBestFile); }

  // What keepBest minimises: the error of the selection this stage trains.
  double stageError(const HeldOutErrors& h) const { return teacherStage() ? h.selectMm : h.lightMm; }

  void saveBest(int atStep, const HeldOutErrors& h) const {
    auto exact = [](double v) {
      std::ostringstream s;
      s.precision(17);
      s << v;
      return s.str();
    };
    SafetensorsFile::write(bestPath(), trainedStateOnHost(),
                           {{"format", "handview-best-weights"},
                            {"stage", trainingStageName(options.stage)},
                            {"step", std::to_string(atStep)},
                            {"heldout_frames", std::to_string(h.frames)},
                            {"select_mm", exact(h.selectMm)},
                            {"light_mm", exact(h.lightMm)},
                            {"centre_mm", exact(h.centreMm)},
                            {"uniform_mm", exact(h.uniformMm)}},
                           torch::kFloat);
  }

  // The best evaluation so far of a resumed run (step, errors), from best.safetensors; step -1 if none.
  std::pair<int, HeldOutErrors> readBestMetadata() const {
    if (!FileSystem::isFile(bestPath())) return {-1, {}};
    const SafetensorsFile file = SafetensorsFile::read(bestPath());
    auto get = [&](const char* key) { return metadataValue(file, key, bestPath(), "HandView's best weights"); };
    if (get("format") != "handview-best-weights" || get("stage") != trainingStageName(options.stage)) {
      throw Error(bestPath() + ": holds other weights than this run's " + trainingStageName(options.stage) + " stage");
    }
    HeldOutErrors h;
    h.frames = std::stoi(get("heldout_frames"));
    h.selectMm = std::stod(get("select_mm"));
    h.lightMm = std::stod(get("light_mm"));
    h.centreMm = std::stod(get("centre_mm"));
    h.uniformMm = std::stod(get("uniform_mm"));
    return {std::stoi(get("step")), h};
  }


  // Keeps the log's header and the rows up to `lastStep`: a run killed after logging but before its
  // checkpoint leaves rows that the resumed run will write again.
  void trimLog(int lastStep) const {
    std::ifstream in(logPath());
    if (!in) return;
    std::ostringstream kept;
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("step,", 0) == 0) {
        kept << line << "\n";
      } else if (!line.empty() && std::stoi(line.substr(0, line.find(','))) <= lastStep) {
        kept << line << "\n";
      }
    }
    in.close();
    AtomicFile::writeText(logPath(), kept.str());
  }

  void appendLog(const TrainingProgress& p) const {
    const bool fresh = !FileSystem::isFile(logPath());
    std::ofstream out(logPath(), std::ios::app);
    if (!out) throw Error(logPath() + ": cannot be written");
    if (fresh) out << kLogHeader << "\n";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const HeldOutErrors& h = p.heldOut;
    out << p.step << "," << trainingStageName(options.stage) << "," << number(p.learningRate) << "," << number(p.loss)
        << "," << number(p.lossA2J) << "," << number(p.lossJoint) << "," << number(p.framesPerS) << ","
        << number(p.elapsedS) << "," << (p.evaluated ? std::to_string(h.frames) : "") << ","
        << number(p.evaluated ? h.selectMm : nan) << "," << number(p.evaluated ? h.lightMm : nan) << ","
        << number(p.evaluated ? h.centreMm : nan) << "," << number(p.evaluated ? h.uniformMm : nan) << "\n";
  }

  std::vector<std::pair<std::string, torch::Tensor>> trainedParameters() const {
    if (!teacherStage()) return parametersOf(*nets.student, "student.");
    auto params = parametersOf(*nets.a2j, nn::ModelNetworks::kA2JPrefix);
    for (auto& p : parametersOf(*nets.teacher, nn::ModelNetworks::kTeacherPrefix)) params.push_back(std::move(p));
    return params;
  }

  std::vector<std::pair<std::string, torch::Tensor>> trainedState() const {
    if (!teacherStage()) return nn::moduleState(*nets.student, "student.");
    auto state = nn::moduleState(*nets.a2j, nn::ModelNetworks::kA2JPrefix);
    for (auto& t : nn::moduleState(*nets.teacher, nn::ModelNetworks::kTeacherPrefix)) state.push_back(std::move(t));
    return state;
  }

  // The trained networks' state as checkpoints and best.safetensors store it.
  std::vector<std::pair<std::string, torch::Tensor>> trainedStateOnHost() const {
    auto tensors = trainedState();
    for (auto& t : tensors) t.second = t.second.to(torch::kCPU);
    return tensors;
  }

  // Loads what trainedStateOnHost() wrote into the networks this stage trains.
  void loadTrainedState(const SafetensorsFile& file) const {
    if (teacherStage()) {
      nn::loadModuleState(*nets.a2j, file, nn::ModelNetworks::kA2JPrefix);
      nn::loadModuleState(*nets.teacher, file, nn::ModelNetworks::kTeacherPrefix);
    } else {
      nn::loadModuleState(*nets.student, file, "student.");
    }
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
  for (auto& [name, p] : m.trainedParameters()) p.set_requires_grad(true);
  m.adam = std::make_unique<nn::Adam>(m.trainedParameters(), m.options.learningRate, m.options.weightDecay);
  FileSystem::makeDirectories(m.outDir);
}

Trainer::~Trainer() = default;

int Trainer::step() const { return impl_->step; }
const ModelBundle& Trainer::bundle() const { return *impl_->bundle; }

void Trainer::saveCheckpoint() const {
  const Impl& m = *impl_;
  auto tensors = m.trainedStateOnHost();
  for (auto& t : m.adam->state()) tensors.push_back(std::move(t));
  const std::map<std::string, std::string> metadata = {
      {"format", "handview-training-checkpoint"},
      {"stage", trainingStageName(m.options.stage)},
      {"step", std::to_string(m.step)},
      {"backbone", m.bundle->info().backbone},
      {"elapsed_s", number(m.elapsedBefore)},
  };
  SafetensorsFile::write(m.checkpointPath(), tensors, metadata, torch::kFloat);
}

int Trainer::resume() {
  Impl& m = *impl_;
  const std::string path = m.checkpointPath();
  if (!FileSystem::isFile(path)) return 0;
  const SafetensorsFile file = SafetensorsFile::read(path);
  auto meta = [&](const std::string& key) { return metadataValue(file, key, path, "a HandView training checkpoint"); };
  if (meta("format") != "handview-training-checkpoint") throw Error(path + ": not a HandView training checkpoint");
  if (meta("stage") != trainingStageName(m.options.stage)) {
    throw Error(path + ": holds the " + meta("stage") + " stage, but this run trains the " +
                trainingStageName(m.options.stage));
  }
  if (meta("backbone") != m.bundle->info().backbone) {
    throw Error(path + ": was trained with a " + meta("backbone") + " backbone, this model has " + m.bundle->info().backbone);
  }
  m.loadTrainedState(file);
  std::vector<std::pair<std::string, torch::Tensor>> adamState;
  for (const auto& [name, t] : file.tensors()) {
    if (name.rfind("adam.", 0) == 0) adamState.emplace_back(name, t.to(m.device));
  }
  m.step = std::stoi(meta("step"));
  m.elapsedBefore = std::stod(meta("elapsed_s").empty() ? "0" : meta("elapsed_s"));
  m.adam->loadState(adamState, m.step, path);
  m.trimLog(m.step);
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
    const Batch b = m.makeBatch(set, frames, m.options.augmentation.any(), seed);
    const Forward fw = m.forward(b);
    const torch::Tensor targets = batch::originalToCrop(b.gtXyz, b.geometry);  // (B, V, J, 3)
    const torch::Tensor targetUv = targets.slice(-1, 0, 2);
    const torch::Tensor anchorJoints = fw.heads.anchorJoints.to(torch::kFloat).view({b.frames, kViews, -1, 2});
    const torch::Tensor lossAnchor = torch::smooth_l1_loss(anchorJoints, targetUv);
    const torch::Tensor lossReg = 0.5 * torch::smooth_l1_loss(fw.joints.slice(-1, 0, 2), targetUv) +
                                  torch::smooth_l1_loss(fw.joints.select(-1, 2), targets.select(-1, 2));
    const torch::Tensor lossA2J = lossAnchor + 3 * lossReg;
    const torch::Tensor lossJoint = torch::smooth_l1_loss(batch::fuseTopK(fw.logits, fw.xyz, m.options.selectViews), b.gtXyz);
    loss = lossA2J + 0.1 * lossJoint;
    p.lossA2J = lossA2J.item<double>();
    p.lossJoint = lossJoint.item<double>();
  } else {
    const torch::Tensor targets = m.teacherTargets(set, frames);
    const Batch b = m.makeBatch(set, frames, m.options.augmentation.depthSigmaMm > 0, seed);
    loss = torch::smooth_l1_loss(100 * m.studentLogits(b.crops), 100 * targets);
  }
  if (!std::isfinite(loss.item<double>())) {
    throw Error("training diverged at step " + std::to_string(m.step) + " (loss is not finite): lower the learning rate");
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
    const Batch b = m.makeBatch(set, frames, false, 0);
    const Forward fw = m.forward(b);
    select += batch::meanJointError(batch::fuseTopK(fw.logits, fw.xyz, m.options.selectViews), b.gtXyz).sum().item<double>();
    centre += batch::meanJointError(fw.xyz.select(1, VirtualCameraRig::kOriginalView), b.gtXyz).sum().item<double>();
    uniform += batch::meanJointError(fw.xyz.mean(1), b.gtXyz).sum().item<double>();
    if (m.nets.student) {
      light += batch::meanJointError(batch::fuseTopK(m.studentLogits(b.crops), fw.xyz, m.options.selectViews), b.gtXyz)
                   .sum()
                   .item<double>();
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
    throw Error("the training frames use the " + train.layoutName() + " layout, the model " + m.bundle->info().jointLayout);
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return m.elapsedBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const int firstStep = m.step;
  HeldOutErrors last;
  bool haveHeldOut = false;
  // A fresh run starts its own record; a resumed one continues the record of the run it resumes.
  auto [bestStep, best] = m.options.keepBest && m.step > 0 ? m.readBestMetadata() : std::pair<int, HeldOutErrors>{-1, {}};
  while (m.step < m.options.steps) {
    TrainingProgress p = trainStep(train, m.framesForStep(m.step, train.size()));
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
        m.saveBest(m.step, last);
        bestStep = m.step;
        best = last;
      }
    }
    m.appendLog(p);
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
    m.loadTrainedState(SafetensorsFile::read(m.bestPath()));
    last = best;
  }
  ModelBundleInfo info = m.bundle->info();
  info.randomWeights = false;
  JsonValue::Object source;
  source["trainer"] = JsonValue("handview train");
  source["stage"] = JsonValue(trainingStageName(m.options.stage));
  source["steps"] = JsonValue(m.step);
  source["batch_frames"] = JsonValue(m.batch);
  source["device"] = JsonValue(deviceName(m.options.device));
  source["training_frames"] = JsonValue(static_cast<int>(train.size()));
  source["wall_time_s"] = JsonValue(elapsed());
  JsonValue::Object stages = info.source.isObject() ? info.source.asObject("source") : JsonValue::Object();
  stages[trainingStageName(m.options.stage)] = JsonValue(source);
  info.source = JsonValue(stages);
  if (haveHeldOut) {
    JsonValue::Object metrics = info.metrics.isObject() ? info.metrics.asObject("metrics") : JsonValue::Object();
    metrics["heldout_frames"] = JsonValue(last.frames);
    metrics["heldout_select" + std::to_string(m.options.selectViews) + "_mm"] = JsonValue(last.selectMm);
    metrics["heldout_centre_view_mm"] = JsonValue(last.centreMm);
    metrics["heldout_uniform25_mean_mm"] = JsonValue(last.uniformMm);
    if (std::isfinite(last.lightMm)) metrics["heldout_light" + std::to_string(m.options.selectViews) + "_mm"] = JsonValue(last.lightMm);
    if (m.options.keepBest && bestStep >= 0) metrics["heldout_best_step"] = JsonValue(bestStep);
    info.metrics = JsonValue(metrics);
  }
  m.bundle->setInfo(info);
  m.bundle->save(m.outDir, true);
}

}  // namespace hv
