// Frames of the procedural hand, each a pure function of (seed, index): the generator behind
// `handview synth`, the trainer's data and the held-out synthetic test sets.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/SyntheticHand.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace hv {

// What makes the hand hard to find in real recordings, each drawn per frame from the seed and the frame
// index (per key pose in a sequence), so a recording stays a pure function of its options. Off: today's
// lone hand with a straight forearm, well inside the image. docs/synthetic-hand.md shows each.
struct SceneClutter {
  bool forearm = false;     // the forearm at any angle to the hand, long enough to leave the image
  bool torso = false;       // a body behind the hand
  bool table = false;       // a table top the hand rests on, with an object on it beside the hand
  bool secondHand = false;  // another hand partly in view
  bool border = false;      // the hand at the image border, partly outside it
  bool holes = false;       // patches without depth, on the hand and around it
  bool any() const { return forearm || torso || table || secondHand || border || holes; }
  // "none", "all" or a comma list of forearm, torso, table, second-hand, border, holes; hv::Error otherwise.
  static SceneClutter fromNames(const std::string& names);
  std::string names() const;  // the inverse: "none", "all" or the comma list
};

struct SyntheticRecordingOptions {
  int frames = 100;
  std::uint64_t seed = 0;
  // false: independent frames, each with its own hand shape, pose, position and sensor noise (training and
  // test sets); true: one hand moving smoothly between key poses every 30 frames while it turns (demos).
  bool sequence = false;
  Dataset camera = Dataset::Nyu;
  SensorModel sensor;
  SceneClutter clutter;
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
  void arrange(HandPose& pose, std::mt19937_64& rng) const;
  SyntheticRecordingOptions options_;
  CameraIntrinsics camera_;
  HandShape sequenceShape_;
  std::vector<HandPose> keys_;  // sequence key poses
};

}  // namespace hv
