// Internal to hv_core: the trainer's batches, the frames of each step as the official feeder picks them
// and their crops, targets and (augmented) view parameters on the device.
#pragma once

#include "ViewBatchMath.h"
#include "hv/core/Trainer.h"
#include "hv/core/TrainingSet.h"
#include "hv/core/VirtualCameraRig.h"

#include <cstdint>
#include <vector>

namespace hv {

// One batch on the device. `geometry` maps joints between the views and the camera; `renderParams` are
// the same parameters in doubles, with any augmentation folded into the rotation.
struct TrainingBatch {
  std::int64_t frames = 0;
  torch::Tensor crops;  // (B, 176, 176) mm
  batch::ViewBatchGeometry geometry;
  torch::Tensor renderParams;  // (B, V, 19) double
  torch::Tensor gtXyz;         // (B, J, 3) float, original camera (augmented)
};

class TrainingBatcher {
 public:
  TrainingBatcher(TrainingAugmentation augmentation, std::int64_t joints, const c10::Device& device);

  // Frames `frames` of `set`, augmented as asked when `augment` (rotation and scale of the whole scene,
  // depth noise), drawn from `seed` so that a resumed run replays the same batch.
  TrainingBatch make(const TrainingSet& set, const std::vector<int>& frames, bool augment, std::uint64_t seed) const;

  // The official feeder: each "epoch" a fresh shuffle (seeded by the run's seed and the epoch),
  // consecutive batches of `batch` frames, the incomplete tail dropped.
  static std::vector<int> framesForStep(int step, size_t setSize, int batch, std::uint64_t seed);

 private:
  TrainingAugmentation augmentation_;
  std::int64_t joints_;
  c10::Device device_;
  VirtualCameraRig rig_ = VirtualCameraRig::grid25();
};

}  // namespace hv
