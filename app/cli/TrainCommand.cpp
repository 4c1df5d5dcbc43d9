#include "TrainCommand.h"

#include "ClutterOption.h"
#include "ProgressLine.h"
#include "hv/core/CentreRefiner.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/core/Trainer.h"
#include "hv/io/RecordingSource.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace {

// The synthetic held-out set: a seed no training run uses by default, so its frames are never trained on.
// `handview synth --seed 1000003 --frames 2000` writes the same frames as a recording.
constexpr std::uint64_t kHeldOutSeed = 1000003;
// --keep-best picks the model by its held-out error, so the synthetic frames it judges by must not be the
// test frames: a validation seed of their own.
constexpr std::uint64_t kValidationSeed = 1000004;

hv::TrainingSet loadSet(const std::string& what, int frames, std::uint64_t seed, const std::string& camera,
                        const std::string& layout, const Eigen::Vector3d& cube, double jitterMm = 0,
                        const std::string& clutter = "none") {
  if (what == "synth") {  // generated on every core at once; synth:SEED:FRAMES goes through openRecording
    hv::SyntheticRecordingOptions o;
    o.frames = frames;
    o.seed = seed;
    o.camera = hv::datasetFromName(camera);
    o.clutter = hv::SceneClutter::fromNames(clutter);
    return hv::TrainingSet::fromSynthetic(hv::SyntheticRecording(o), cube, 0, frames, jitterMm);
  }
  const auto recording = hv::openRecording(what);
  if (recording->jointLayout().empty()) throw hv::Error(what + ": has no ground truth to train on");
  if (recording->jointLayout() != layout) {
    throw hv::Error(what + ": its joints are in the " + recording->jointLayout() + " layout, the model predicts " +
                    layout);
  }
  const int count = frames > 0 ? std::min(frames, recording->frameCount()) : recording->frameCount();
  return hv::TrainingSet::fromFrames(
      count, [&](int i) { return recording->frame(i); }, layout, cube, jitterMm);
}

}  // namespace

TrainCommand::TrainCommand(CLI::App& app) {
  command_ = app.add_subcommand("train", "Train A2J and the teacher (stage 1) or distill the student (stage 2)");
  command_->footer(
      "Examples:\n"
      "  handview train --stage teacher --data synth --frames 12000 --steps 3000 --out runs/teacher --device cuda\n"
      "  handview train --stage student --model runs/teacher --data synth --steps 1500 --out runs/bundle\n"
      "  handview train --stage teacher --out runs/teacher --resume      # continue an interrupted run\n"
      "  handview train --stage centre --model runs/bundle --frames 3000 --steps 3000 --out runs/with-centre\n"
      "OUT receives checkpoint.safetensors (weights, Adam state, step), training_log.csv and the bundle.");
  command_
      ->add_option("--stage", stage_,
                   "teacher (A2J + teacher, L_A2J + 0.1 L_J), student (L_light) or centre (the hand-centre "
                   "refinement, added to the --model bundle)")
      ->check(CLI::IsMember({"teacher", "student", "centre"}));
  hv::cli::addClutterOption(command_, clutter_, "none; all for the centre stage");
  command_->add_option("--data", data_,
                       "synth (the procedural hand, generated up front) or a recording with ground truth");
  command_->add_option("--out", out_, "Output folder")->required();
  command_->add_option("--model", model_,
                       "Student stage: the trained teacher bundle. Teacher stage: weights to start from");
  command_->add_flag("--resume", resume_, "Continue from OUT/checkpoint.safetensors");
  command_->add_option("--device", device_, "cpu or cuda (default: the fastest available)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  command_
      ->add_option("--backbone", backbone_, "A2J backbone for a new model: resnet18, resnet34, resnet50, resnet18-tiny")
      ->check(CLI::IsMember({"resnet18", "resnet34", "resnet50", "resnet18-tiny"}));
  command_->add_option("--steps", steps_, "Total optimisation steps (a resumed run continues up to it)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--batch", batch_, "Frames per step (default: 10 teacher, 32 student, as the official configs)");
  command_->add_option("--lr", lr_, "Adam learning rate (official 5e-4)")->check(CLI::PositiveNumber);
  command_->add_option("--gamma", gamma_, "Learning-rate decay factor (official 0.95) ...");
  command_->add_option("--decay-every", decayEvery_, "... applied every this many steps")->check(CLI::PositiveNumber);
  command_->add_option("--select", select_, "Teacher stage: L_J fuses the top-N views (official default 3)")
      ->check(CLI::Range(1, 25));
  command_->add_option("--frames", frames_, "Training frames (synth: generated; a recording: the first N, 0 = all)");
  command_->add_option("--seed", seed_,
                       "Seed of the synthetic training frames, the batch order and the initial weights");
  command_->add_option("--heldout", heldOut_,
                       "Held-out frames: synth (seed 1000003, the default with --data synth; with "
                       "--keep-best the validation seed 1000004) or a recording");
  command_->add_flag("--keep-best", keepBest_,
                     "Ship the weights of the best held-out evaluation (SELECT-N, LIGHT-N for "
                     "the student), kept in best.safetensors, not the last step's");
  command_->add_option("--eval-every", evalEvery_, "Held-out evaluation every N steps (0: only at the end)");
  command_->add_option("--eval-frames", evalFrames_, "Held-out frames per evaluation")->check(CLI::PositiveNumber);
  command_->add_option("--checkpoint-every", checkpointEvery_, "Checkpoint every N steps (and at the end)");
  command_->add_option("--max-time", maxTime_,
                       "Stop after this many seconds of training (checkpointed; --resume continues)");
  command_->add_flag("--fp32", fp32_, "No bf16 mixed precision on CUDA");
  command_->add_option("--rotate", rotate_,
                       "Augmentation: in-plane rotation up to +-DEG (off by default, as officially)");
  command_->add_option("--scale", scale_, "Augmentation: scale range A:B (default 1:1, off)");
  command_->add_option("--depth-noise", depthNoise_, "Augmentation: Gaussian depth noise (mm) on the hand");
  command_
      ->add_option("--jitter", jitter_,
                   "Augmentation: crop centres moved up to this far (mm) from the ground truth's, fixed per frame")
      ->check(CLI::Range(0.0, 100.0));
  command_->add_option("--name", name_, "Name of the bundle written");
  command_->add_option("--camera", camera_, "Synthetic data: camera preset")->check(CLI::IsMember(hv::datasetNames()));
  command_->add_option("--cube", cube_, "Crop cube edge (mm) of a new model")->check(CLI::PositiveNumber);
  command_->add_flag("--quiet", quiet_, "No progress on stderr");
  command_->add_flag("--json", json_, "Print a JSON summary");
}

// The centre stage: the learned hand-centre refinement, trained on cluttered synthetic frames and added to
// a copy of the --model bundle (its other networks unchanged).
int TrainCommand::runCentre() const {
  if (model_.empty())
    throw CLI::ValidationError("--model", "the centre stage adds the refinement to a bundle: name it");
  if (data_ != "synth")
    throw CLI::ValidationError("--data", "the centre stage trains on synthetic frames (synth) only");
  const auto bundle = hv::ModelBundle::load(model_);
  if (bundle->info().jointLayout != hv::JointLayout::handView21().name) {
    throw hv::Error(model_ + ": the centre stage learns the HandView-21 centre rule; this model predicts " +
                    bundle->info().jointLayout);
  }
  hv::CentreTrainingOptions o;
  o.frames = frames_;
  o.seed = seed_;
  o.steps = steps_;
  if (batch_ > 0) o.batch = batch_;
  if (command_->get_option("--lr")->count() > 0) o.learningRate = lr_;
  o.locatorCubeMm = bundle->info().cubeMm.x();
  o.cubeMm = std::round(bundle->info().cubeMm.x() * 1.1);
  o.heldOutFrames = evalFrames_;
  o.maxTimeS = maxTime_;
  o.clutter = clutter_.empty() ? "all" : clutter_;
  o.device = device_.empty() ? hv::fastestDevice() : hv::deviceFromName(device_);
  hv::FileSystem::makeDirectories(out_);
  o.logPath = hv::FileSystem::join(out_, "training_log_centre.csv");
  ProgressLine progress("train", steps_, quiet_);
  progress.note("preparing the crops of " + std::to_string(frames_) + " synthetic frames (clutter: " + o.clutter + ")");
  const hv::CentreTrainingResult r = hv::trainCentreRefiner(o, [&](const hv::CentreTrainingProgress& p) {
    if (p.phase == "train") progress.update(p.step, "loss " + ProgressLine::fixed(p.loss, 5));
    if (p.phase == "eval") progress.note("held-out evaluation on " + std::to_string(o.heldOutFrames) + " frames");
  });
  bundle->setCentreRefiner(r.refiner);
  hv::ModelBundleInfo info = bundle->info();
  if (!name_.empty()) info.name = name_;
  hv::Json source;
  source["trainer"] = "handview train";
  source["stage"] = "centre";
  source["steps"] = r.steps;
  source["training_frames"] = frames_;
  source["training_crops"] = r.trainingCrops;
  source["clutter"] = o.clutter;
  source["seed"] = static_cast<std::int64_t>(seed_);
  source["device"] = hv::deviceName(o.device);
  source["wall_time_s"] = r.wallTimeS;
  source["parameters"] = static_cast<std::int64_t>(r.refiner->parameterCount());
  info.source["centre"] = source;
  if (r.heldOutFrames > 0) {
    info.metrics["heldout_centre_frames"] = r.heldOutFrames;
    info.metrics["heldout_centre_depth_median_mm"] = r.coarseMedianMm;
    info.metrics["heldout_centre_refined_median_mm"] = r.refinedMedianMm;
    info.metrics["heldout_centre_refined_mean_mm"] = r.refinedMeanMm;
  }
  bundle->setInfo(info);
  bundle->save(out_);
  progress.finish("centre refinement trained to step " + std::to_string(r.steps) + " in " +
                  ProgressLine::fixed(r.wallTimeS, 0) + " s; held-out centre error (median) " +
                  ProgressLine::fixed(r.coarseMedianMm, 1) + " mm from depth, " +
                  ProgressLine::fixed(r.refinedMedianMm, 1) + " mm refined; bundle written to " + out_);
  if (json_) {
    hv::Json out;
    out["stage"] = "centre";
    out["steps"] = r.steps;
    out["training_crops"] = r.trainingCrops;
    out["wall_time_s"] = r.wallTimeS;
    out["heldout"]["frames"] = r.heldOutFrames;
    out["heldout"]["failures"] = r.heldOutFailures;
    out["heldout"]["depth_median_mm"] = r.coarseMedianMm;
    out["heldout"]["depth_mean_mm"] = r.coarseMeanMm;
    out["heldout"]["refined_median_mm"] = r.refinedMedianMm;
    out["heldout"]["refined_mean_mm"] = r.refinedMeanMm;
    out["out"] = out_;
    std::cout << out.dump(2) << "\n";
  }
  return 0;
}

int TrainCommand::run() const {
  if (stage_ == "centre") return runCentre();
  hv::TrainingOptions options;
  options.stage = hv::trainingStageFromName(stage_);
  options.steps = steps_;
  options.batchFrames = batch_;
  options.learningRate = lr_;
  options.gamma = gamma_;
  options.decayEverySteps = decayEvery_;
  options.selectViews = select_;
  options.device = device_.empty() ? hv::fastestDevice() : hv::deviceFromName(device_);
  options.mixedPrecision = !fp32_;
  options.evalEvery = evalEvery_;
  options.evalFrames = evalFrames_;
  options.checkpointEvery = checkpointEvery_;
  options.seed = seed_;
  options.keepBest = keepBest_;
  options.maxSeconds = maxTime_;
  options.augmentation.rotationDeg = rotate_;
  options.augmentation.depthSigmaMm = depthNoise_;
  const size_t colon = scale_.find(':');
  if (colon == std::string::npos) throw CLI::ValidationError("--scale", "expects A:B, for example 0.9:1.1");
  options.augmentation.scaleMin = std::stod(scale_.substr(0, colon));
  options.augmentation.scaleMax = std::stod(scale_.substr(colon + 1));
  options.validate();

  const std::string checkpoint = hv::FileSystem::join(out_, "checkpoint.safetensors");
  if (!resume_ && hv::FileSystem::exists(checkpoint)) {
    throw hv::Error(checkpoint + ": a run is already there; pass --resume to continue it or choose another --out");
  }

  std::shared_ptr<hv::ModelBundle> bundle;
  if (options.stage == hv::TrainingStage::Student) {
    if (model_.empty()) throw CLI::ValidationError("--model", "the student stage needs the trained teacher bundle");
    bundle = hv::ModelBundle::load(model_);
    bundle->addRandomStudent(seed_);
  } else if (!model_.empty()) {
    bundle = hv::ModelBundle::load(model_);
  } else {
    hv::ModelBundleInfo info;
    info.jointLayout = hv::JointLayout::handView21().name;
    if (data_ != "synth") info.jointLayout = hv::openRecording(data_)->jointLayout();
    if (info.jointLayout.empty()) throw hv::Error(data_ + ": has no ground truth to train on");
    info.camera = hv::datasetFromName(camera_);
    info.cubeMm = Eigen::Vector3d::Constant(cube_);
    info.backbone = backbone_;
    info.hasStudent = false;
    bundle = hv::ModelBundle::createRandom(info, seed_);
  }
  hv::ModelBundleInfo info = bundle->info();
  if (!name_.empty())
    info.name = name_;
  else if (info.randomWeights)
    info.name =
        "handview-" + (data_ == "synth" ? std::string("synth") : hv::FileSystem::stem(data_)) + "-" + info.backbone;
  info.description =
      "Trained by handview train on " +
      (data_ == "synth" ? std::to_string(frames_) + " synthetic frames (seed " + std::to_string(seed_) + ")" : data_);
  bundle->setInfo(info);

  if (keepBest_ && heldOut_.empty() && data_ != "synth") {
    throw CLI::ValidationError("--keep-best", "needs held-out frames to judge by (--heldout)");
  }
  ProgressLine progress("train", steps_, quiet_);
  const Eigen::Vector3d cube = bundle->info().cubeMm;
  progress.note("preparing " + (data_ == "synth" ? std::to_string(frames_) + " synthetic frames" : data_));
  const hv::TrainingSet train = loadSet(data_, frames_, seed_, camera_, bundle->info().jointLayout, cube, jitter_,
                                        clutter_.empty() ? "none" : clutter_);
  std::string heldOutSource = heldOut_.empty() && data_ == "synth" ? "synth" : heldOut_;
  std::optional<hv::TrainingSet> heldOut;
  if (!heldOutSource.empty()) {
    heldOut = loadSet(heldOutSource, evalFrames_, keepBest_ ? kValidationSeed : kHeldOutSeed, camera_,
                      bundle->info().jointLayout, cube);
  }
  progress.note(std::to_string(train.size()) + " training frames (" + std::to_string(train.skipped()) +
                " without a valid hand skipped)" +
                (heldOut ? ", " + std::to_string(heldOut->size()) + " held out" : ""));

  hv::Trainer trainer(bundle, options, out_);
  if (resume_) {
    const int step = trainer.resume();
    progress.note(step > 0 ? "resuming at step " + std::to_string(step)
                           : "no checkpoint in " + out_ + ": starting afresh");
  }
  hv::TrainingProgress last;
  trainer.run(train, heldOut ? &*heldOut : nullptr, [&](const hv::TrainingProgress& p) {
    last = p;
    std::string detail = "loss " + ProgressLine::fixed(p.loss, 4);
    if (options.stage == hv::TrainingStage::Teacher)
      detail += " (a2j " + ProgressLine::fixed(p.lossA2J, 4) + ", joint " + ProgressLine::fixed(p.lossJoint, 3) + ")";
    detail += ", " + ProgressLine::fixed(p.framesPerS, 0) + " frames/s";
    if (p.evaluated) {
      const hv::HeldOutErrors& h = p.heldOut;
      std::string text = "step " + std::to_string(p.step) + ": held-out select-" + std::to_string(select_) + " " +
                         ProgressLine::fixed(h.selectMm, 2) + " mm, centre view " + ProgressLine::fixed(h.centreMm, 2) +
                         " mm, mean of 25 " + ProgressLine::fixed(h.uniformMm, 2) + " mm";
      if (std::isfinite(h.lightMm))
        text += ", light-" + std::to_string(select_) + " " + ProgressLine::fixed(h.lightMm, 2) + " mm";
      progress.note(text);
    }
    progress.update(p.step, detail);
  });
  progress.finish("trained to step " + std::to_string(trainer.step()) + ", bundle written to " + out_);
  if (json_) {
    hv::Json out;
    out["stage"] = stage_;
    out["steps"] = trainer.step();
    out["loss"] = last.loss;
    out["training_frames"] = static_cast<int>(train.size());
    out["out"] = out_;
    out["elapsed_s"] = last.elapsedS;
    if (last.evaluated) {
      out["heldout"]["frames"] = last.heldOut.frames;
      out["heldout"]["select_mm"] = last.heldOut.selectMm;
      out["heldout"]["centre_mm"] = last.heldOut.centreMm;
      out["heldout"]["uniform_mean_mm"] = last.heldOut.uniformMm;
      if (std::isfinite(last.heldOut.lightMm)) out["heldout"]["light_mm"] = last.heldOut.lightMm;
    }
    std::cout << out.dump(2) << "\n";
  }
  return 0;
}
