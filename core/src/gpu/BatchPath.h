// Internal to hv_core: Pipeline's batched CUDA path, many frames per launch, with its graph and
// folded-weight caches.
#pragma once

#include "gpu/CudaGraphCache.h"
#include "gpu/FoldedWeightCache.h"
#include "gpu/WeightAddress.h"
#include "hv/core/BatchInFlight.h"
#include "hv/core/CameraIntrinsics.h"
#include "hv/core/HandCrop.h"
#include "hv/core/PipelineOptions.h"
#include "hv/core/ViewSelection.h"
#include "hv/core/VirtualCameraRig.h"

#include <atomic>
#include <vector>

namespace hv {

namespace nn {
struct ModelNetworks;
}

class BatchPath {
 public:
  // `networks` must already live on `device` (a CUDA device) in the layout options.channelsLast says.
  BatchPath(nn::ModelNetworks& networks, const c10::Device& device, const PipelineOptions& options);

  // The host's share of a batch (crops and render parameters into pinned memory), then the rest queued on
  // the next lane: upload, the selector on the GPU (the student's top-N picks the views to render without a
  // host round trip), one render launch for all frames x views, one A2J batch, the fusion, the download.
  // Uniform, teacher and student selection; random selection goes frame by frame (Pipeline::estimate).
  void start(BatchInFlight::State& state, const std::vector<HandCrop>& crops,
             const std::vector<CameraIntrinsics>& intrinsics, const SelectionOptions& options) const;
  // Waits for the batch and gives its estimates; an fp16 batch that overflowed runs again in fp32.
  std::vector<Estimate> finish(BatchInFlight::State& state) const;

  bool cudaGraphs() const { return graphs_.enabled(); }

 private:
  CudaGraphCache::Pending queue(const std::vector<at::Tensor>& inputs, const SelectionOptions& options,
                                c10::ScalarType dtype, int lane) const;
  // The device side of one batch, what queue() captures or runs: (fused joints, weights, views) per frame.
  std::vector<at::Tensor> compute(const std::vector<at::Tensor>& deviceInputs, const SelectionOptions& options,
                                  c10::ScalarType dtype, const FoldedWeightCache::Folded* folded) const;

  nn::ModelNetworks& nets_;
  c10::Device device_;
  VirtualCameraRig rig_ = VirtualCameraRig::grid25();
  c10::ScalarType half_;  // A2J's
  bool channelsLast_, fuse_;
  int lanes_;
  WeightAddress weights_;
  // Caches: filling them changes no result, so a const (thread-safe) batch may.
  mutable CudaGraphCache graphs_;
  mutable FoldedWeightCache folded_;
  mutable std::atomic<int> nextLane_{0};
};

}  // namespace hv
