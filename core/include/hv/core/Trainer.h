// Training as method.md §5.4, §6.3 and §7 specify: stage 1 trains A2J and the teacher jointly on all 25
// views with L = L_A2J + 0.1 L_J; stage 2 freezes them and distills the student (L_light, beta = 100).
// Checkpoints (weights + Adam moments + step) are safetensors, so a run resumes exactly where it stopped.
#pragma once

#include "hv/core/Device.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/TrainingSet.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace hv {

enum class TrainingStage { Teacher, Student };
std::string trainingStageName(TrainingStage stage);
TrainingStage trainingStageFromName(const std::string& name);  // "teacher", "student"

// All off by default, as in every official config (method.md §1.3). Rotation and scale act on the point
// cloud about the hand centre as the views are rendered, so crops, targets and views stay consistent;
// the student (stage 2) sees the original crop and only takes the depth noise.
struct TrainingAugmentation {
  double depthSigmaMm = 0;  // Gaussian noise on foreground pixels
  double rotationDeg = 0;   // in-plane rotation ~ U(-r, r)
  double scaleMin = 1, scaleMax = 1;
  bool any() const { return depthSigmaMm > 0 || rotationDeg > 0 || scaleMin != 1 || scaleMax != 1; }
};

struct TrainingOptions {
  TrainingStage stage = TrainingStage::Teacher;
  int steps = 1000;
  int batchFrames = 0;  // 0: the official 10 frames (x 25 views) for the teacher, 32 for the student
  double learningRate = 5e-4, weightDecay = 1e-6;
  double gamma = 0.95;  // ExponentialLR factor, applied every decayEverySteps (an official "epoch")
  int decayEverySteps = 500;
  int selectViews = 3;   // stage 1: L_J fuses the teacher's top-N views (the official default N)
  double dropout = 0.5;  // in the networks being trained (A2J x3/x4 and the teacher, or the student)
  Device device = Device::Cpu;
  bool mixedPrecision = true;  // bf16 autocast on CUDA; the CPU always runs fp32
  TrainingAugmentation augmentation;
  int evalEvery = 100;        // held-out errors every N steps (and at the end)
  int evalFrames = 256;       // held-out frames per evaluation
  int checkpointEvery = 200;  // and at the end
  // Keep the weights of the best held-out evaluation (SELECT-N for the teacher stage, LIGHT-N for the
  // student) in outDir/best.safetensors and ship those rather than the last step's. The held-out frames
  // then choose the model: they must not be the test frames.
  bool keepBest = false;
  double maxSeconds = 0;  // > 0: stop (checkpoint, evaluate, save) once this run has trained so long
  std::uint64_t seed = 0;
  void validate() const;  // hv::Error with the reason
};

struct HeldOutErrors {
  int frames = 0;
  double selectMm = 0;   // teacher top-N confidence fusion (SELECT-N, error_3d_conf)
  double lightMm = 0;    // student top-N (LIGHT-N); NaN without a student
  double centreMm = 0;   // the original view alone (center_error_3d)
  double uniformMm = 0;  // plain mean of all 25 views (error_3d_fused)
};

struct TrainingProgress {
  int step = 0, steps = 0;
  double loss = 0, lossA2J = 0, lossJoint = 0;  // stage 2: loss = L_light, the others 0
  double learningRate = 0;
  double elapsedS = 0, framesPerS = 0;
  bool evaluated = false;  // heldOut holds fresh errors
  HeldOutErrors heldOut;
};

class Trainer {
 public:
  // Trains `bundle`'s networks in place. Stage 2 needs a bundle with a trained teacher and a student.
  // `outDir` receives checkpoint.safetensors, training_log.csv, with keepBest best.safetensors, and at the
  // end the bundle itself.
  Trainer(std::shared_ptr<ModelBundle> bundle, TrainingOptions options, std::string outDir);
  ~Trainer();

  // Continues from outDir/checkpoint.safetensors if it exists (weights, Adam state, step, stage check);
  // returns the step it continues from (0 when there is no checkpoint).
  int resume();
  int step() const;
  const ModelBundle& bundle() const;

  // Trains until options.steps, logging, evaluating `heldOut` (may be null) and checkpointing along the
  // way, then saves the bundle (F16) into outDir. `progress` is called after every step.
  void run(const TrainingSet& train, const TrainingSet* heldOut,
           const std::function<void(const TrainingProgress&)>& progress = {});
  // One optimisation step on the given frames of `set`; returns its losses (before the update).
  TrainingProgress trainStep(const TrainingSet& set, const std::vector<int>& frames);
  // Held-out errors of the current weights on the first `maxFrames` frames of `set`.
  HeldOutErrors evaluate(const TrainingSet& set, int maxFrames) const;
  void saveCheckpoint() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hv
