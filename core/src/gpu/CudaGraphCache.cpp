#include "gpu/CudaGraphCache.h"

#include "hv/core/Log.h"

#include <ATen/ATen.h>
#include <ATen/autocast_mode.h>
#include <c10/util/Exception.h>

#include <stdexcept>

#ifdef HV_TORCH_CUDA
#include <ATen/cuda/CUDAEvent.h>
#include <ATen/cuda/CUDAGraph.h>
#include <c10/cuda/CUDACachingAllocator.h>
#include <c10/cuda/CUDAGuard.h>
#include <c10/cuda/CUDAStream.h>
#include <cuda_runtime_api.h>
#endif

namespace hv {

namespace {
std::vector<at::Tensor> upload(const std::vector<at::Tensor>& host, const c10::Device& device) {
  std::vector<at::Tensor> out;
  for (const at::Tensor& t : host) out.push_back(t.to(device, /*non_blocking=*/true));
  return out;
}

// The first `rows` rows of each (all of them when negative), copied to the host. From the GPU the copies
// are queued, into pinned memory, on the current stream.
std::vector<at::Tensor> download(const std::vector<at::Tensor>& device, std::int64_t rows = -1) {
  std::vector<at::Tensor> out;
  for (const at::Tensor& t : device) {
    const at::Tensor part = rows < 0 ? t : t.narrow(0, 0, rows);
    if (!part.is_cuda()) {
      out.push_back(part.to(at::kCPU));
      continue;
    }
    out.push_back(at::empty(part.sizes(), part.options().device(at::kCPU).pinned_memory(true)));
    out.back().copy_(part, /*non_blocking=*/true);
  }
  return out;
}
}  // namespace

struct CudaGraphCache::Lanes {
#ifdef HV_TORCH_CUDA
  std::vector<c10::cuda::CUDAStream> streams;
#endif
};

std::vector<at::Tensor> CudaGraphCache::Pending::wait() {
#ifdef HV_TORCH_CUDA
  if (downloaded_) static_cast<at::cuda::CUDAEvent*>(downloaded_.get())->synchronize();
#endif
  downloaded_.reset();
  return outputs_;
}

struct CudaGraphCache::Graph {
#ifdef HV_TORCH_CUDA
  at::cuda::CUDAGraph graph;
#endif
  bool captured = false;
  int lane = 0;
  std::vector<at::Tensor> inputs;   // on the device, at the addresses the graph reads
  std::vector<at::Tensor> outputs;  // on the device, rewritten by every replay
};

CudaGraphCache::CudaGraphCache() = default;
CudaGraphCache::~CudaGraphCache() {
#ifdef HV_TORCH_CUDA
  if (!graphs_.empty()) cudaDeviceSynchronize();  // batches left unwaited for still use the graphs' pools
#endif
}

bool CudaGraphCache::supported() {
#ifdef HV_TORCH_CUDA
  return true;
#else
  return false;
#endif
}

CudaGraphCache::Pending CudaGraphCache::startEagerly(const std::vector<at::Tensor>& hostInputs,
                                                     const c10::Device& device, const Computation& compute) const {
  return queueDownload(compute(upload(hostInputs, device)), -1, device);
}

CudaGraphCache::Pending CudaGraphCache::queueDownload(const std::vector<at::Tensor>& deviceOutputs, std::int64_t rows,
                                                      const c10::Device& device) {
  Pending pending;
  pending.outputs_ = download(deviceOutputs, rows);
#ifdef HV_TORCH_CUDA
  if (device.is_cuda()) {
    auto done = std::make_shared<at::cuda::CUDAEvent>();
    done->record(c10::cuda::getCurrentCUDAStream(device.index()));
    pending.downloaded_ = done;
  }
#else
  (void)device;
#endif
  return pending;
}

std::unique_ptr<CudaGraphCache::Graph> CudaGraphCache::capture(const std::vector<at::Tensor>& hostInputs,
                                                               const c10::Device& device, const Computation& compute,
                                                               int lane) {
  auto graph = std::make_unique<Graph>();
  graph->lane = lane;
#ifdef HV_TORCH_CUDA
  graph->inputs = upload(hostInputs, device);
  const bool cacheWas = at::autocast::is_autocast_cache_enabled();
  // Lazy set-up (cuBLAS and cuDNN handles, cuDNN's algorithm search) must happen before the capture, and
  // autocast must not keep weight casts made inside it.
  at::autocast::set_autocast_cache_enabled(false);
  const c10::cuda::CUDAStream side = c10::cuda::getStreamFromPool(false, device.index());
  cudaDeviceSynchronize();
  {
    c10::cuda::CUDAStreamGuard onSide(side);
    try {
      for (int warm = 0; warm < 2; ++warm) compute(graph->inputs);
      side.synchronize();
      // A lane's graphs share one memory pool: their replays are serialised on the lane's stream, so one
      // graph's intermediates may live where another's did. Other lanes' replays may run at the same time.
      decltype(graph->graph.pool()) pool = {0, 0};  // a new pool, unless a graph of this lane has one
      for (const auto& [family, sizes] : graphs_) {
        for (const auto& [batch, other] : sizes) {
          if (other->captured && other->lane == lane && pool == decltype(pool){0, 0}) pool = other->graph.pool();
        }
      }
      graph->graph.capture_begin(pool);
      try {
        graph->outputs = compute(graph->inputs);
        graph->graph.capture_end();
        graph->captured = true;
      } catch (...) {
        try {
          graph->graph.capture_end();  // gives the allocator back its normal pools, then reports the break
        } catch (...) {
        }
        throw;
      }
    } catch (const c10::OutOfMemoryError&) {
      at::autocast::set_autocast_cache_enabled(cacheWas);
      cudaGetLastError();
      throw;
    } catch (const std::exception& e) {
      graph->outputs.clear();
      cudaGetLastError();
      Log::warning("CUDA graph capture failed, running this batch shape eagerly: " +
                   std::string(e.what()).substr(0, 300));
    }
  }
  at::autocast::set_autocast_cache_enabled(cacheWas);
  cudaDeviceSynchronize();
#else
  (void)hostInputs;
  (void)device;
  (void)compute;
#endif
  return graph;
}

void CudaGraphCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
#ifdef HV_TORCH_CUDA
  if (!graphs_.empty()) cudaDeviceSynchronize();  // a lane's replay may still use its pool
  graphs_.clear();
  c10::cuda::CUDACachingAllocator::emptyCache();
#else
  graphs_.clear();
#endif
}

CudaGraphCache::Pending CudaGraphCache::start(const std::string& key, const std::vector<at::Tensor>& hostInputs,
                                              const c10::Device& device, const Computation& compute, int lane) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!device.is_cuda()) return startEagerly(hostInputs, device, compute);
#ifdef HV_TORCH_CUDA
  if (!lanes_) lanes_ = std::make_unique<Lanes>();
  while (lanes_->streams.size() <= static_cast<size_t>(lane)) {
    lanes_->streams.push_back(c10::cuda::getStreamFromPool(/*isHighPriority=*/false, device.index()));
  }
  const c10::cuda::CUDAStream stream = lanes_->streams[static_cast<size_t>(lane)];
  {
    at::cuda::CUDAEvent callerDone;
    callerDone.record(c10::cuda::getCurrentCUDAStream(device.index()));
    callerDone.block(stream);
  }
  const c10::cuda::CUDAStreamGuard onLane(stream);
  if (!enabled_ || hostInputs.empty()) return startEagerly(hostInputs, device, compute);
  const std::int64_t batch = hostInputs[0].size(0);
  std::string family = std::to_string(lane) + "|" + key;
  for (const at::Tensor& t : hostInputs) {
    if (t.dim() == 0 || t.size(0) != batch)
      throw std::invalid_argument("CudaGraphCache: inputs of different batch sizes");
    family += "|" + std::string(c10::toString(t.scalar_type()));
    for (std::int64_t d = 1; d < t.dim(); ++d) family += "," + std::to_string(t.size(d));
  }
  BatchSizes& sizes = graphs_[family];
  auto found = sizes.lower_bound(batch);  // this size, or the smallest larger one
  while (found != sizes.end() && found->first != batch && !found->second->captured) ++found;
  if (found == sizes.end() || found->first > 4 * batch) {
    constexpr size_t kMaxGraphs = 48;  // then start afresh rather than grow without end
    size_t count = 0;
    for (const auto& [other, otherSizes] : graphs_) count += otherSizes.size();
    if (count >= kMaxGraphs) {
      cudaDeviceSynchronize();  // other lanes' replays may still be reading and writing their pools
      graphs_.clear();
    }
    found = graphs_[family].emplace(batch, capture(hostInputs, device, compute, lane)).first;
  }
  Graph& graph = *found->second;
  if (!graph.captured) return startEagerly(hostInputs, device, compute);
  const std::int64_t rows = found->first;
  for (size_t i = 0; i < hostInputs.size(); ++i) {
    at::Tensor& in = graph.inputs[i];
    in.narrow(0, 0, batch).copy_(hostInputs[i], /*non_blocking=*/true);
    if (rows > batch) {
      std::vector<std::int64_t> padded = in.sizes().vec();
      padded[0] = rows - batch;
      in.narrow(0, batch, rows - batch).copy_(in.narrow(0, batch - 1, 1).expand(padded));
    }
  }
  graph.graph.replay();
  return queueDownload(graph.outputs, batch, device);
#else
  (void)key;
  (void)lane;
  return startEagerly(hostInputs, device, compute);
#endif
}

}  // namespace hv
