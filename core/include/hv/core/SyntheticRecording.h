// Frames of the procedural hand, each a pure function of (seed, index): the generator behind
// `handview synth`, the trainer's data and the held-out synthetic test sets.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/SyntheticHand.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hv {

struct SyntheticRecordingOptions {
  int frames = 100;
  std::uint64_t seed = 0;
  // false: independent frames, each with its own hand shape, pose, position and sensor noise (training and
  // test sets); true: one hand moving smoothly between key poses every 30 frames while it turns (demos).
  bool sequence = false;
  Dataset camera = Dataset::Nyu;
  SensorModel sensor;
};

class SyntheticRecording {
 public:
  explicit SyntheticRecording(SyntheticRecordingOptions options);

  int frameCount() const { return options_.frames; }
  const SyntheticRecordingOptions& options() const { return options_; }
  std::string name() const;
  const CameraIntrinsics& camera() const { return camera_; }
  // Frame i with exact HandView-21 ground truth. Thread-safe and independent of the order frames are asked for.
  DepthFrame frame(int index) const;
  HandPose pose(int index) const;

 private:
  SyntheticRecordingOptions options_;
  CameraIntrinsics camera_;
  HandShape sequenceShape_;
  std::vector<HandPose> keys_;  // sequence key poses
};

}  // namespace hv
