// The batched CUDA path of Pipeline: host staging, the device computation, the fp16 rerun.
#include "gpu/BatchPath.h"

#include "AutocastScope.h"
#include "TensorFusion.h"
#include "ViewBatchMath.h"
#include "ViewBatchRenderer.h"
#include "gpu/BatchInFlightState.h"
#include "hv/core/Error.h"
#include "hv/core/Log.h"
#include "hv/core/ViewGeometry.h"
#include "nn/ModelNetworks.h"

#include <c10/util/Exception.h>
#include <torch/torch.h>
#include <cstring>
#include <tuple>

namespace hv {

BatchPath::BatchPath(nn::ModelNetworks& networks, const c10::Device& device, const PipelineOptions& options)
    : nets_(networks),
      device_(device),
      half_(options.precision == Precision::BFloat16  ? torch::kBFloat16
            : options.precision == Precision::Float16 ? torch::kHalf
                                                      : torch::kFloat),
      channelsLast_(options.channelsLast),
      fuse_(options.fusedConvolutions),
      lanes_(options.batchesInFlight),
      weights_(networks),
      folded_(networks) {
  graphs_.setEnabled(options.cudaGraphs);
  // Graphs mean fixed shapes, for which cuDNN's one-off search for the fastest algorithm pays back.
  if (options.cudaGraphs) at::globalContext().setBenchmarkCuDNN(true);
}

std::vector<at::Tensor> BatchPath::compute(const std::vector<at::Tensor>& in, const SelectionOptions& options,
                                           c10::ScalarType dtype, const FoldedWeightCache::Folded* folded) const {
  const torch::Tensor &cropsMm = in[0], &depth = in[1], &allParams = in[2];
  const std::int64_t frames = cropsMm.size(0), joints = nets_.a2j->jointCount();
  const bool student = options.selector == Selector::Student;

  // The views to render: the student's top N, or the given ones (uniform: the subset; teacher: all 25).
  torch::Tensor index, studentTop;
  if (student) {
    torch::Tensor logits;
    if (folded) {
      // The student through its folded ResNet (eval mode: no dropout before the last fc).
      const nn::FoldedResNet& resnet = *folded->student;
      const torch::nn::Linear& head = nets_.student->head();
      logits = torch::linear(resnet.classify(resnet.forward(nn::StudentConfidenceNetImpl::inputFromCrops(cropsMm)).x4),
                             head->weight, head->bias);
    } else {
      logits = nets_.student->forwardCrops(cropsMm);
    }
    std::tie(studentTop, index) = logits.topk(options.views, 1);
  } else {
    index = in[3];
  }
  const std::int64_t n = index.size(1);
  const torch::Tensor params = allParams.gather(1, index.unsqueeze(-1).expand({frames, n, allParams.size(2)}));
  const batch::ViewBatchGeometry geometry{params.to(torch::kFloat), depth.select(1, 0), depth.select(1, 1)};
  const torch::Tensor viewsMm = ViewBatchRenderer::render(cropsMm, params).to(torch::kFloat);

  // A2J in `dtype`, and the teacher (fp32) where it selects or weights the views.
  const bool needTeacher = options.selector == Selector::Teacher ||
                           (options.selector == Selector::Uniform && options.fusion == Fusion::Confidence);
  torch::Tensor cropJoints, teacherLogits;
  if (folded) {
    const nn::DecodedHeads heads = folded->a2j->forward(batch::normalisedViews(viewsMm, geometry), needTeacher);
    cropJoints = heads.joints;
    if (needTeacher) teacherLogits = nets_.teacher->forwardMaps(heads.teacherMaps, frames, n).logits;
  } else {
    nn::A2JOutput heads;
    {
      AutocastScope scope(true, dtype);
      heads = nets_.a2j->forward(batch::normalisedViews(viewsMm, geometry));
    }
    cropJoints = heads.joints;
    if (needTeacher) {
      teacherLogits = nets_.teacher
                          ->forward(heads.classification.to(torch::kFloat).view({frames, n, -1, joints}),
                                    heads.regression.to(torch::kFloat).view({frames, n, -1, joints, 2}),
                                    heads.depth.to(torch::kFloat).view({frames, n, -1, joints}))
                          .logits;
    }
  }
  torch::Tensor xyz = batch::cropToOriginal(cropJoints.to(torch::kFloat).view({frames, n, joints, 3}), geometry);

  // Fusion: the weights of the N fused views and those views' joints.
  torch::Tensor chosenLogits;
  if (options.selector == Selector::Teacher) {
    torch::Tensor pick;
    std::tie(chosenLogits, pick) = teacherLogits.topk(options.views, 1);
    xyz = xyz.gather(1, pick.view({frames, options.views, 1, 1}).expand({frames, options.views, joints, 3}));
    index = index.gather(1, pick);
  } else {
    chosenLogits = student ? studentTop : teacherLogits;
  }
  const torch::Tensor weights = batch::fusionWeights(options.fusion, chosenLogits, xyz);
  // One tensor, so that the results come back in one copy (each blocking download is one more wait).
  const torch::Tensor fused = batch::fuseJoints(xyz, weights).view({frames, -1});
  return {torch::cat({fused, weights, index.to(torch::kFloat)}, 1)};
}

// Device side queued on `lane` (see CudaGraphCache::start). Only A2J runs in the batch precision. The
// student and the teacher stay in fp32: they decide which views are fused, and a confidence rounded
// differently can swap a view for another, millimetres away (in bf16 the teacher's swaps made teacher-3
// differ from fp32 by 0.13 mm on average), while they cost little.
CudaGraphCache::Pending BatchPath::queue(const std::vector<at::Tensor>& inputs, const SelectionOptions& options,
                                         c10::ScalarType dtype, int lane) const {
  const std::int64_t frames = inputs[0].size(0);
  const std::string address = weights_.key();
  try {
    const FoldedWeightCache::Folded* folded = fuse_ ? &folded_.get(address, dtype, channelsLast_) : nullptr;
    const CudaGraphCache::Computation computation = [this, &options, dtype, folded](const std::vector<at::Tensor>& in) {
      return compute(in, options, dtype, folded);
    };
    const std::string key = graphs_.enabled()
                                ? selectorName(options.selector) + "/" + std::to_string(options.views) + "/" +
                                      fusionName(options.fusion) + "/" + address + "/" + c10::toString(dtype) +
                                      (folded ? "/folded " + std::to_string(folded->generation) : "")
                                : std::string();
    return graphs_.start(key, inputs, device_, computation, lane);
  } catch (const c10::OutOfMemoryError& e) {
    // A batch too large for the card: the graphs' memory pools and LibTorch's cached blocks, most of what was
    // in use, go back, and the caller learns that smaller batches may fit.
    graphs_.clear();
    const std::string why = e.what_without_backtrace();
    throw GpuMemoryError("a batch of " + std::to_string(frames) + " frames does not fit in the GPU's memory (" +
                         why.substr(0, why.find(" Including")) + ")");
  }
}

void BatchPath::start(BatchInFlight::State& state, const std::vector<HandCrop>& crops,
                      const std::vector<CameraIntrinsics>& intrinsics, const SelectionOptions& options) const {
  if (options.selector == Selector::Student && !nets_.student) {
    throw Error("this model has no student network: use the teacher or uniform selector");
  }
  torch::InferenceMode inference;
  const std::int64_t frames = static_cast<std::int64_t>(crops.size()), size = HandCrop::kSize;

  // Host side, in pinned memory: the crops, their depth normalisation, every view's render parameters and,
  // for uniform selection, the views. Everything after the upload runs on the GPU without a host round
  // trip, which is what lets the whole batch be one CUDA graph.
  const auto pinned = [](torch::ScalarType type) { return torch::TensorOptions().dtype(type).pinned_memory(true); };
  torch::Tensor hostCrops = torch::empty({frames, size, size}, pinned(torch::kFloat));
  torch::Tensor hostDepth = torch::empty({frames, 2}, pinned(torch::kFloat));  // centre depth, half the cube
  std::vector<ViewGeometry> geometries;
  for (std::int64_t f = 0; f < frames; ++f) {
    const HandCrop& c = crops[static_cast<size_t>(f)];
    std::memcpy(hostCrops[f].data_ptr<float>(), c.depthMm.data(), sizeof(float) * c.depthMm.size());
    hostDepth[f][0] = static_cast<float>(c.centreUvd.z());
    hostDepth[f][1] = static_cast<float>(c.cubeMm.z() / 2);
    geometries.emplace_back(c, intrinsics[static_cast<size_t>(f)], rig_);
  }
  std::vector<torch::Tensor> inputs = {
      hostCrops, hostDepth,
      ViewBatchRenderer::renderParams(geometries, VirtualCameraRig::uniformSubset(25)).pin_memory()};
  if (options.selector != Selector::Student) {
    const std::vector<int> subset =
        VirtualCameraRig::uniformSubset(options.selector == Selector::Uniform ? options.views : 25);
    inputs.push_back(torch::tensor(std::vector<std::int64_t>(subset.begin(), subset.end()), torch::kLong)
                         .unsqueeze(0)
                         .expand({frames, -1})
                         .contiguous()
                         .pin_memory());
  }

  state.inputs = std::move(inputs);
  state.dtype = half_;
  state.lane = nextLane_.fetch_add(1) % lanes_;
  state.pending = queue(state.inputs, options, half_, state.lane);
}

std::vector<Estimate> BatchPath::finish(BatchInFlight::State& state) const {
  torch::InferenceMode inference;
  const SelectionOptions& options = state.options;
  // Per frame: the fused joints (x, y, z each), the N views' weights, the N views.
  torch::Tensor results = state.pending->wait()[0];
  const std::int64_t frames = results.size(0), joints = nets_.a2j->jointCount(), jointValues = joints * 3;
  // fp16 tops out at 65504: weights or a depth range unlike the training data's could overflow it, and the
  // poses would come back NaN. Such a batch runs again in fp32.
  if (state.dtype == torch::kHalf && !torch::isfinite(results).all().item<bool>()) {
    static std::atomic<bool> told{false};
    if (!told.exchange(true)) {
      Log::warning("fp16 overflowed in a batch of " + std::to_string(frames) +
                   " frames; such batches are rerun in fp32 (--precision fp32 or bf16 avoids the rerun)");
    }
    results = queue(state.inputs, options, torch::kFloat, state.lane).wait()[0];
  }
  results = results.contiguous();
  std::vector<Estimate> out;
  for (std::int64_t f = 0; f < frames; ++f) {
    Estimate e;
    const float* row = results[f].data_ptr<float>();
    for (int k = 0; k < options.views; ++k) {
      e.weights.push_back(row[jointValues + k]);
      e.views.push_back(static_cast<int>(row[jointValues + options.views + k]));
    }
    e.xyzMm = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(row, joints, 3).cast<double>();
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace hv
