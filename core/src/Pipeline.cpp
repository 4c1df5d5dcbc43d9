// The pipeline's set-up and its dispatch between the eager path and the batched CUDA path.
#include "hv/core/Pipeline.h"

#include "EagerPipeline.h"
#include "gpu/BatchInFlightState.h"
#include "gpu/BatchPath.h"
#include "hv/core/Error.h"
#include "hv/core/Version.h"
#include "nn/ModelNetworks.h"

#include <torch/torch.h>
#include <algorithm>
#include <chrono>
#include <thread>

namespace hv {
namespace {

// Convolution weights (A2J's and the student's; the teacher has none) in NHWC or NCHW order.
void layOutConvolutions(nn::ModelNetworks& nets, bool channelsLast) {
  std::vector<torch::Tensor> params = nets.a2j->parameters();
  if (nets.student) {
    for (const torch::Tensor& p : nets.student->parameters()) params.push_back(p);
  }
  torch::NoGradGuard noGrad;
  for (torch::Tensor& p : params) {
    if (p.dim() == 4) {
      p.set_data(p.contiguous(channelsLast ? torch::MemoryFormat::ChannelsLast : torch::MemoryFormat::Contiguous));
    }
  }
}

}  // namespace

Pipeline::Pipeline(std::shared_ptr<ModelBundle> bundle, const PipelineOptions& options)
    : bundle_(std::move(bundle)), options_(options) {
  if (!bundle_) throw Error("the pipeline needs a model bundle");
  options_.validate();
  const bool cuda = options_.device == Device::Cuda;
  if (cuda && !cudaUsable()) {
    throw Error("CUDA was asked for, but this build or machine has no usable GPU (use --device cpu)");
  }
  if (!cuda && torch::get_num_threads() < static_cast<int>(std::thread::hardware_concurrency())) {
    torch::set_num_threads(static_cast<int>(std::thread::hardware_concurrency()));
  }
  const torch::Device device = cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
  nn::ModelNetworks& nets = bundle_->networks();
  nets.a2j->to(device);
  nets.teacher->to(device);
  if (nets.student) nets.student->to(device);
  eager_ = std::make_unique<EagerPipeline>(nets, device);
  if (cuda) {
    layOutConvolutions(nets, options_.channelsLast);
    batch_ = std::make_unique<BatchPath>(nets, device, options_);
  }
}

Pipeline::~Pipeline() = default;

void Pipeline::setCpuThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

Precision Pipeline::batchPrecision() const { return batch_ ? options_.precision : Precision::Float32; }
bool Pipeline::cudaGraphs() const { return batch_ && batch_->cudaGraphs(); }
bool Pipeline::channelsLast() const { return batch_ && options_.channelsLast; }
bool Pipeline::fusedConvolutions() const { return batch_ && options_.fusedConvolutions; }
int Pipeline::batchesInFlight() const { return batch_ ? options_.batchesInFlight : 1; }

FrameAnalysis Pipeline::analyze(const DepthFrame& frame, const Eigen::Vector3d& centreUvd) const {
  const auto start = std::chrono::steady_clock::now();
  const HandCrop crop = HandCrop::fromFrame(frame, centreUvd, bundle_->info().cubeMm);
  const double cropMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  FrameAnalysis analysis = analyze(crop, frame.intrinsics);
  analysis.timings.cropMs = cropMs;
  return analysis;
}

FrameAnalysis Pipeline::analyze(const HandCrop& crop, const CameraIntrinsics& intrinsics) const {
  return eager_->analyze(crop, intrinsics);
}

Estimate Pipeline::estimate(const HandCrop& crop, const CameraIntrinsics& intrinsics, const SelectionOptions& options,
                            StageTimings* timings) const {
  return eager_->estimate(crop, intrinsics, options, timings);
}

BatchInFlight::BatchInFlight() = default;
BatchInFlight::~BatchInFlight() = default;
BatchInFlight::BatchInFlight(BatchInFlight&&) noexcept = default;
BatchInFlight& BatchInFlight::operator=(BatchInFlight&&) noexcept = default;

std::vector<Estimate> Pipeline::estimateBatch(const std::vector<HandCrop>& crops,
                                              const std::vector<CameraIntrinsics>& intrinsics,
                                              const SelectionOptions& options) const {
  BatchInFlight batch = startBatch(crops, intrinsics, options);
  return finishBatch(batch);
}

BatchInFlight Pipeline::startBatch(const std::vector<HandCrop>& crops, const std::vector<CameraIntrinsics>& intrinsics,
                                   const SelectionOptions& options) const {
  options.validate();
  if (crops.size() != intrinsics.size()) throw Error("a batch needs one camera per crop");
  BatchInFlight batch;
  batch.state_ = std::make_unique<BatchInFlight::State>();
  BatchInFlight::State& state = *batch.state_;
  state.options = options;
  if (crops.empty()) return batch;
  if (!batch_ || options.selector == Selector::Random) {
    for (size_t f = 0; f < crops.size(); ++f) state.estimates.push_back(estimate(crops[f], intrinsics[f], options));
    return batch;
  }
  batch_->start(state, crops, intrinsics, options);
  return batch;
}

std::vector<Estimate> Pipeline::finishBatch(BatchInFlight& batch) const {
  if (!batch.state_) throw Error("finishBatch: a batch that was finished already, or never started");
  const std::unique_ptr<BatchInFlight::State> state = std::move(batch.state_);
  if (!state->pending) return std::move(state->estimates);
  return batch_->finish(*state);
}

}  // namespace hv
