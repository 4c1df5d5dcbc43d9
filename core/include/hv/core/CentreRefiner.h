// The learned refinement of a coarse hand centre (DeepPrior++'s centre refinement): a small CNN sees a
// metric crop around the current centre and regresses the offset to the ground-truth rule's centre;
// applied a few times, each from the last. Lives in a model bundle (model.json: networks.centre).
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/core/Device.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hv {

class CentreRefiner {
 public:
  static constexpr int kInputSize = 64;  // the crop the network sees: kInputSize x kInputSize depths

  ~CentreRefiner();
  CentreRefiner(const CentreRefiner&) = delete;
  CentreRefiner& operator=(const CentreRefiner&) = delete;

  // Untrained (default initialisation, seeded). `cubeMm`: edge of the metric crop it looks through.
  static std::shared_ptr<CentreRefiner> createRandom(double cubeMm, int iterations, std::uint64_t seed);
  // Strict, as every bundle file: missing or mis-shaped tensors, bad metadata are hv::Errors naming the file.
  static std::shared_ptr<CentreRefiner> load(const std::string& path);
  void save(const std::string& path, bool halfPrecision = true) const;

  // The network's input for a centre (u, v, depth mm): depth relative to the centre over half the cube,
  // clamped to [-1, 1], on a kInputSize grid spanning the cube at the centre's depth; no depth and
  // outside the image read as 1 (background).
  static std::vector<float> input(const DepthFrame& frame, const Eigen::Vector3d& centreUvd, double cubeMm);
  // `iterations` steps (default: the trained number) from `coarseUvd`; returns the refined (u, v, depth mm).
  // A step that would leave the camera's field or its depth range is not taken.
  Eigen::Vector3d refine(const DepthFrame& frame, const Eigen::Vector3d& coarseUvd, int iterations = -1) const;
  // One step for a batch of inputs (B x kInputSize^2): the predicted offsets (B x 3, mm, camera frame).
  Eigen::MatrixX3d offsetsMm(const std::vector<float>& inputs, int count) const;

  double cubeMm() const { return cubeMm_; }
  int iterations() const { return iterations_; }
  std::int64_t parameterCount() const;

  // For the trainer (hv_core internal): the torch module behind it.
  struct Network;
  Network& network() { return *network_; }

 private:
  CentreRefiner();
  double cubeMm_ = 300;
  int iterations_ = 3;
  std::unique_ptr<Network> network_;
};

// The centre stage of `handview train`: the refiner trained on synthetic frames with clutter.
struct CentreTrainingOptions {
  int frames = 3000;      // synthetic training frames (each gives several crops)
  int cropsPerFrame = 6;  // one at the depth locator's centre, the others around the true centre
  std::uint64_t seed = 0;
  int steps = 3000;
  int batch = 64;
  double learningRate = 1e-3;
  double cubeMm = 300;         // the refiner's crop
  double locatorCubeMm = 280;  // the depth locator's cube: the model's crop cube
  int iterations = 3;
  int heldOutFrames = 300;  // synthetic frames of a validation seed, with the same clutter
  std::uint64_t heldOutSeed = 1000004;
  double maxTimeS = 0;          // 0: no limit
  std::string clutter = "all";  // SceneClutter::fromNames
  int plainEvery = 4;           // every n-th training frame without clutter (0: none), as most recordings are
  std::string logPath;          // CSV: step, loss, learning rate, elapsed seconds (and held-out errors)
  Device device = Device::Cpu;  // where the network trains; the crops are made on the CPU either way
};

struct CentreTrainingProgress {
  int step = 0, steps = 0;
  double loss = 0, elapsedS = 0;
  std::string phase;  // "data", "train", "eval"
};

struct CentreTrainingResult {
  std::shared_ptr<CentreRefiner> refiner;
  int steps = 0, trainingCrops = 0;
  double wallTimeS = 0, dataTimeS = 0;
  // Held-out distance (mm) to the ground-truth rule's centre: the depth locator alone, then refined.
  double coarseMedianMm = 0, coarseMeanMm = 0, refinedMedianMm = 0, refinedMeanMm = 0;
  int heldOutFrames = 0, heldOutFailures = 0;  // failures: frames where the depth locator found nothing
};

CentreTrainingResult trainCentreRefiner(const CentreTrainingOptions& options,
                                        const std::function<void(const CentreTrainingProgress&)>& progress = {});

}  // namespace hv
