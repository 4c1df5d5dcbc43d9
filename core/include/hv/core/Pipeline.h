// The whole method for one frame: render the virtual views, run A2J and both confidence nets, fuse.
#pragma once

#include "hv/core/BatchInFlight.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/ViewSelection.h"

#include <memory>

namespace hv {

enum class Device { Cpu, Cuda };
std::string deviceName(Device d);
Device deviceFromName(const std::string& name);  // "cpu", "cuda"
Device fastestDevice();

// Arithmetic of A2J in the batched CUDA path: fp32, or bf16/fp16 (convolutions in half precision; decoding,
// the selection networks, fusion and the view mappings in fp32). An fp16 batch whose poses overflow to
// NaN or infinity runs again in fp32.
enum class Precision { Float32, BFloat16, Float16 };
std::string precisionName(Precision p);               // "fp32", "bf16", "fp16"
Precision precisionFromName(const std::string& name);

class Pipeline {
 public:
  // The bundle's networks are moved to `device` and put in inference mode. CPU: LibTorch uses every core.
  explicit Pipeline(std::shared_ptr<const ModelBundle> bundle, Device device = Device::Cpu,
                    Precision batchPrecision = Precision::Float32);
  ~Pipeline();

  // LibTorch's CPU threads for every pipeline of the process (a GUI keeps one core for itself).
  static void setCpuThreads(int threads);

  const ModelBundle& bundle() const { return *bundle_; }
  Device device() const { return device_; }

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
  // With setCudaGraphs(true), each batch shape (frames, selector, N, fusion) is captured once as a CUDA graph
  // and replayed after that; a smaller batch (down to a quarter) replays a larger one's graph, padded.
  // Throws GpuMemoryError when the batch does not fit in the GPU's memory (smaller ones may).
  std::vector<Estimate> estimateBatch(const std::vector<HandCrop>& crops, const std::vector<CameraIntrinsics>& intrinsics,
                                      const SelectionOptions& options) const;
  // estimateBatch in two halves, so that the GPU need not wait for the host between batches: startBatch
  // does the host's share, queues the rest (upload, graph, download into pinned memory) and returns;
  // finishBatch waits for that batch and gives its estimates (or throws what estimateBatch would). With
  // setBatchesInFlight(k), consecutive batches take turns on k CUDA streams, each with its own graphs and
  // memory, so that up to k batches run on the GPU at once: one fills the GPU's idle time between another's
  // small kernels (batch-1 LIGHT-3 about doubles with k = 3 on an H200; docs/performance.md), for k times the
  // memory. Batches may be finished in any order. On the CPU startBatch does all the work.
  BatchInFlight startBatch(const std::vector<HandCrop>& crops, const std::vector<CameraIntrinsics>& intrinsics,
                           const SelectionOptions& options) const;
  std::vector<Estimate> finishBatch(BatchInFlight& batch) const;
  void setBatchesInFlight(int batches);  // 1 (the default) to 8; the CPU keeps 1
  int batchesInFlight() const;
  // What estimateBatch runs A2J in: the precision asked for on CUDA, fp32 on the CPU (which goes frame by frame).
  Precision batchPrecision() const { return precision_; }

  // CUDA graphs for estimateBatch, where the build's LibTorch has CUDA (PyTorch's does, Debian's does not).
  // Off by default: the first batch of each shape then costs cuDNN's algorithm search and a capture (about
  // 2.5 s for the bundled model), which later batches win back (docs/performance.md); off runs every kernel
  // eagerly.
  void setCudaGraphs(bool on);
  bool cudaGraphs() const;
  // Convolution weights in channels-last (NHWC) order on CUDA, which cuDNN's tensor-core kernels read
  // (faster in every measured case); off (the default) keeps NCHW. It changes the bundle's networks, so
  // every pipeline sharing them.
  void setChannelsLast(bool on);
  bool channelsLast() const { return channelsLast_; }
  // estimateBatch on CUDA with every batch norm folded into its convolution and convolution, bias, residual
  // and ReLU as one cuDNN kernel where cuDNN has one (1.3-1.9x the frames/s of the modules on an H200).
  // The folded weights are copies, made on the first batch after the weights moved (device, memory layout)
  // or the precision changed: weights overwritten in place later need a new Pipeline. Off (the default)
  // runs the networks' own modules. In fp16 the fused path is also the closer to fp32 (docs/performance.md).
  void setFusedConvolutions(bool on);
  bool fusedConvolutions() const;

 private:
  struct Impl;
  std::shared_ptr<const ModelBundle> bundle_;
  Device device_;
  Precision precision_;
  bool channelsLast_ = false;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hv
