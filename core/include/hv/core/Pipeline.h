// The whole method for one frame: render the virtual views, run A2J and both confidence nets, fuse.
#pragma once

#include "hv/core/BatchInFlight.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/PipelineOptions.h"
#include "hv/core/ViewSelection.h"

#include <memory>

namespace hv {

class BatchPath;
class EagerPipeline;

class Pipeline {
 public:
  // The bundle's networks are moved to options.device, on CUDA laid out as options.channelsLast says, and
  // put in inference mode: the pipeline changes the bundle, so every pipeline sharing it (the last one made
  // decides the layout). CPU: LibTorch uses every core.
  explicit Pipeline(std::shared_ptr<ModelBundle> bundle, const PipelineOptions& options = PipelineOptions());
  ~Pipeline();

  // LibTorch's CPU threads for every pipeline of the process (a GUI keeps one core for itself). Static, not
  // an option: LibTorch has one thread pool per process, which no one pipeline owns.
  static void setCpuThreads(int threads);

  const ModelBundle& bundle() const { return *bundle_; }
  const PipelineOptions& options() const { return options_; }  // as asked
  Device device() const { return options_.device; }

  // Crops the frame around centreUvd with the model's cube, then analyses the crop.
  FrameAnalysis analyze(const DepthFrame& frame, const Eigen::Vector3d& centreUvd) const;
  // All 25 views through A2J in one batch, the teacher over all 25 and over each uniform subset, the student.
  FrameAnalysis analyze(const HandCrop& crop, const CameraIntrinsics& intrinsics) const;

  // The efficient path: the student (or the uniform subset) first, then only the N chosen views are
  // rendered and inferred. Gives the same pose as select(analyze(...), options). Teacher and random
  // selection need all 25 views and take the analyze path.
  Estimate estimate(const HandCrop& crop, const CameraIntrinsics& intrinsics, const SelectionOptions& options,
                    StageTimings* timings = nullptr) const;

  // Many frames at once. On CUDA: one upload, the selector on the GPU (the student's top-N picks the views
  // to render without a host round trip), one render launch for all frames x views, one A2J batch, the
  // fusion on the GPU, one download; A2J in the pipeline's batch precision, the student and the teacher in
  // fp32 (they choose the views). On the CPU: estimate() per frame.
  // With options.cudaGraphs, each batch shape (frames, selector, N, fusion) is captured once as a CUDA graph
  // and replayed after that; a smaller batch (down to a quarter) replays a larger one's graph, padded.
  // Throws GpuMemoryError when the batch does not fit in the GPU's memory (smaller ones may).
  std::vector<Estimate> estimateBatch(const std::vector<HandCrop>& crops,
                                      const std::vector<CameraIntrinsics>& intrinsics,
                                      const SelectionOptions& options) const;
  // estimateBatch in two halves, so that the GPU need not wait for the host between batches: startBatch
  // does the host's share, queues the rest (upload, graph, download into pinned memory) and returns;
  // finishBatch waits for that batch and gives its estimates (or throws what estimateBatch would). With
  // options.batchesInFlight k, consecutive batches take turns on k CUDA streams, so that up to k batches run
  // on the GPU at once. Batches may be finished in any order. On the CPU startBatch does all the work.
  BatchInFlight startBatch(const std::vector<HandCrop>& crops, const std::vector<CameraIntrinsics>& intrinsics,
                           const SelectionOptions& options) const;
  std::vector<Estimate> finishBatch(BatchInFlight& batch) const;

  // What runs, which on the CPU is not always what was asked: the CPU goes frame by frame in fp32, one batch
  // in flight, without graphs, fused convolutions or channels-last.
  Precision batchPrecision() const;
  bool cudaGraphs() const;  // and only where the build's LibTorch has CUDA (PyTorch's does, Debian's does not)
  bool channelsLast() const;
  bool fusedConvolutions() const;
  int batchesInFlight() const;

 private:
  std::shared_ptr<ModelBundle> bundle_;
  PipelineOptions options_;
  std::unique_ptr<EagerPipeline> eager_;
  std::unique_ptr<BatchPath> batch_;  // CUDA only
};

}  // namespace hv
