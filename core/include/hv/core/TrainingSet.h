// The trainer's data: hand crops at the ground-truth centre with their joints, held in memory (a crop is
// 124 KB, so even 20 000 frames fit comfortably), built from any frames that carry ground truth.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/HandCrop.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace hv {

class SyntheticRecording;

struct TrainingSample {
  HandCrop crop;
  CameraIntrinsics intrinsics;
  Eigen::MatrixX3d xyzMm;  // ground-truth joints, original camera (mm), in the set's layout
};

class TrainingSet {
 public:
  TrainingSet(std::string layoutName, Eigen::Vector3d cubeMm);

  // Crops `frame` at its ground-truth centre (the official rule). Throws hv::Error naming the frame when it
  // has no ground truth or another layout; returns false (and counts it) when no valid hand is in the cube,
  // which the official feeders skip as well. `centreOffsetMm` moves the crop centre (centre jitter).
  bool add(const DepthFrame& frame, const Eigen::Vector3d& centreOffsetMm = Eigen::Vector3d::Zero());
  // Frames [first, first + count) of a synthetic recording, generated on every core.
  // `centreJitterMm` > 0 (augmentation): each crop's centre moves by an offset drawn uniformly from a
  // ball of that radius, fixed per frame index, so the networks learn to cope with a located centre
  // that is not the ground truth's.
  static TrainingSet fromSynthetic(const SyntheticRecording& recording, const Eigen::Vector3d& cubeMm, int first,
                                   int count, double centreJitterMm = 0);
  // `count` frames from `frameAt` (any source; called from one thread at a time in index order).
  static TrainingSet fromFrames(int count, const std::function<DepthFrame(int)>& frameAt, const std::string& layoutName,
                                const Eigen::Vector3d& cubeMm, double centreJitterMm = 0);
  // The crop-centre offset (mm) frame `index` gets with `centreJitterMm`.
  static Eigen::Vector3d centreJitter(int index, double centreJitterMm);

  size_t size() const { return samples_.size(); }
  bool empty() const { return samples_.empty(); }
  const TrainingSample& operator[](size_t i) const { return samples_[i]; }
  int skipped() const { return skipped_; }
  const std::string& layoutName() const { return layoutName_; }
  const Eigen::Vector3d& cubeMm() const { return cubeMm_; }

 private:
  std::string layoutName_;
  Eigen::Vector3d cubeMm_;
  std::vector<TrainingSample> samples_;
  int skipped_ = 0;
};

}  // namespace hv
