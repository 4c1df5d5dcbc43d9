// Internal to hv_core: Pipeline's eager path, one frame at a time through the networks' own modules.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ViewSelection.h"
#include "hv/core/VirtualCameraRig.h"

#include <c10/core/Device.h>

namespace hv {

namespace nn {
struct ModelNetworks;
}

class EagerPipeline {
 public:
  // `networks` must already live on `device`; they stay the caller's.
  EagerPipeline(nn::ModelNetworks& networks, const c10::Device& device);

  // All 25 views through A2J, the teacher over all 25 and over each uniform subset, the student.
  FrameAnalysis analyze(const HandCrop& crop, const CameraIntrinsics& intrinsics) const;
  // The student (or the uniform subset) first, then only the N chosen views; teacher and random selection
  // take analyze() and select().
  Estimate estimate(const HandCrop& crop, const CameraIntrinsics& intrinsics, const SelectionOptions& options,
                    StageTimings* timings) const;

 private:
  nn::ModelNetworks& nets_;
  c10::Device device_;
  VirtualCameraRig rig_ = VirtualCameraRig::grid25();
};

}  // namespace hv
