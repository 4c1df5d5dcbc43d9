// Internal to hv_core: GPU computations of fixed shapes, captured once as CUDA graphs and then replayed.
#pragma once

#include <ATen/core/Tensor.h>
#include <c10/core/Device.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace hv {

class CudaGraphCache {
 public:
  using Computation = std::function<std::vector<at::Tensor>(const std::vector<at::Tensor>& deviceInputs)>;

  CudaGraphCache();
  ~CudaGraphCache();
  CudaGraphCache(const CudaGraphCache&) = delete;
  CudaGraphCache& operator=(const CudaGraphCache&) = delete;

  // Whether this build can capture graphs (LibTorch with its CUDA runtime; Debian's CPU LibTorch cannot).
  static bool supported();
  void setEnabled(bool on) { enabled_ = on && supported(); }  // off to begin with
  bool enabled() const { return enabled_; }
  // Drops every graph, and with them their memory pool, and gives LibTorch's cached GPU memory back.
  void clear();

  // Outputs that start() queued for download: host tensors (pinned), complete once wait() has returned.
  class Pending {
   public:
    std::vector<at::Tensor> wait();

   private:
    friend class CudaGraphCache;
    std::vector<at::Tensor> outputs_;
    std::shared_ptr<void> downloaded_;  // the CUDA event after the download, in CUDA builds
  };

  // Queues the upload of `hostInputs` (CPU tensors, pinned for speed) to `device`, `compute` on them and the
  // download of its outputs, and returns; wait() gives the outputs. Every input and output has the batch as
  // its first dimension, and `compute` treats the batch's rows independently. With graphs enabled, the first
  // call for `key` and a batch size warms `compute` up and captures it; later calls replay it: one launch
  // instead of hundreds, which is most of the time of a small batch. A smaller batch replays the graph of a
  // larger one, up to 4x its size, padded with copies of its last row: a capture costs several runs of the
  // batch and cuDNN's search, so the short last batch of a recording is cheaper padded. `compute` must
  // not synchronise with the host.
  // The work goes on CUDA stream `lane`. Each lane has its own stream, graphs and memory pool, so that work
  // on different lanes runs side by side; on one lane it runs in order, which is what lets a lane's graph
  // reuse its input and output buffers. A lane's stream first waits for the caller's current stream (the
  // weights may have been made there). Without CUDA the work is done before start() returns.
  // Calls are serialised (their GPU work is not). If a capture fails, that shape runs eagerly from then on
  // (said once through hv::Log), unless it failed for want of GPU memory: that c10::OutOfMemoryError is rethrown,
  // as an eager run of the same shape would need more.
  Pending start(const std::string& key, const std::vector<at::Tensor>& hostInputs, const c10::Device& device,
                const Computation& compute, int lane = 0);

 private:
  struct Graph;
  struct Lanes;
  using BatchSizes = std::map<std::int64_t, std::unique_ptr<Graph>>;
  Pending startEagerly(const std::vector<at::Tensor>& hostInputs, const c10::Device& device,
                       const Computation& compute) const;
  // The download of the first `rows` rows of each output (all when negative) queued on the current stream,
  // and the event that marks its end.
  static Pending queueDownload(const std::vector<at::Tensor>& deviceOutputs, std::int64_t rows,
                               const c10::Device& device);
  std::unique_ptr<Graph> capture(const std::vector<at::Tensor>& hostInputs, const c10::Device& device,
                                 const Computation& compute, int lane);

  bool enabled_ = false;
  mutable std::mutex mutex_;
  std::map<std::string, BatchSizes> graphs_;  // by lane, key and the inputs' types and shapes less the batch
  std::unique_ptr<Lanes> lanes_;              // the lanes' streams, made on first use
};

}  // namespace hv
