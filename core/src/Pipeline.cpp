// The inference pipeline on LibTorch (CPU or CUDA).
#include "hv/core/Pipeline.h"

#include "ViewBatchRenderer.h"
#include "hv/core/Error.h"
#include "hv/core/Log.h"
#include "hv/core/Version.h"
#include "hv/core/ViewGeometry.h"
#include "nn/ModelNetworks.h"

#include "AutocastScope.h"
#include "CudaGraphCache.h"
#include "ViewBatchMath.h"
#include "nn/FoldedA2J.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>
#include <thread>
#include <c10/util/Exception.h>
#include <torch/cuda.h>
#include <torch/torch.h>

namespace hv {

std::string deviceName(Device d) { return d == Device::Cuda ? "cuda" : "cpu"; }

Device deviceFromName(const std::string& name) {
  if (name == "cpu") return Device::Cpu;
  if (name == "cuda") return Device::Cuda;
  throw Error("unknown device '" + name + "' (known: cpu, cuda)");
}

Device fastestDevice() { return cudaUsable() ? Device::Cuda : Device::Cpu; }

std::string precisionName(Precision p) {
  return p == Precision::BFloat16 ? "bf16" : p == Precision::Float16 ? "fp16" : "fp32";
}

Precision precisionFromName(const std::string& name) {
  if (name == "fp32") return Precision::Float32;
  if (name == "bf16") return Precision::BFloat16;
  if (name == "fp16") return Precision::Float16;
  throw Error("unknown precision '" + name + "' (known: fp32, bf16, fp16)");
}

struct Pipeline::Impl {
  Impl(nn::ModelNetworks& networks, torch::Device onDevice) : nets(networks), device(onDevice) {}
  nn::ModelNetworks& nets;
  torch::Device device;
  VirtualCameraRig rig = VirtualCameraRig::grid25();
  mutable CudaGraphCache graphs;
  int lanes = 1;  // batches in flight: each on its own lane of `graphs`
  mutable std::atomic<int> nextLane{0};

  // The folded copies of A2J (in the batch precision) and of the student's ResNet (fp32) for
  // setFusedConvolutions, by what they were made from: weightsAddress(), A2J's dtype and the memory format.
  struct Folded {
    int generation = 0;  // a new one for every copy: captured graphs read the old copies' addresses
    std::optional<nn::FoldedA2J> a2j;
    std::optional<nn::FoldedResNet> student;
  };
  bool fuse = false;
  mutable std::mutex foldedMutex;
  mutable std::map<std::string, Folded> folded;  // two at most: the batch precision and an fp32 rerun's
  mutable int foldedGeneration = 0;

  const Folded& foldedFor(const std::string& address, c10::ScalarType half, bool channelsLast) const {
    const c10::MemoryFormat format = channelsLast ? c10::MemoryFormat::ChannelsLast : c10::MemoryFormat::Contiguous;
    const std::string source = address + "/" + c10::toString(half) + "/" + (channelsLast ? "nhwc" : "nchw");
    std::lock_guard<std::mutex> lock(foldedMutex);
    auto found = folded.find(source);
    if (found == folded.end()) {
      if (folded.size() >= 2) folded.clear();  // the weights moved: the old copies are of no more use
      found = folded.emplace(source, Folded()).first;
      Folded& f = found->second;
      f.a2j.emplace(*nets.a2j, half, format);
      if (nets.student) f.student.emplace(nets.student->backbone(), torch::kFloat, format);
      f.generation = ++foldedGeneration;
    }
    return found->second;
  }

  // Wall time of one stage; on CUDA the stage is synchronised first so that the time is its own.
  class Stage {
   public:
    Stage(const Impl& impl, double& ms) : impl_(impl), ms_(ms), start_(std::chrono::steady_clock::now()) {}
    ~Stage() {
      if (impl_.device.is_cuda()) torch::cuda::synchronize();
      ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }

   private:
    const Impl& impl_;
    double& ms_;
    std::chrono::steady_clock::time_point start_;
  };

  torch::Tensor cropTensor(const HandCrop& crop) const {
    return torch::from_blob(const_cast<float*>(crop.depthMm.data()), {1, HandCrop::kSize, HandCrop::kSize}, torch::kFloat)
        .to(device);
  }

  // Renders `views` of the crop: (V, 176, 176) depth in mm as float.
  torch::Tensor render(const ViewGeometry& geometry, const std::vector<int>& views,
                       const torch::Tensor& cropOnDevice) const {
    const torch::Tensor params = ViewBatchRenderer::renderParams({geometry}, views).to(device);
    return ViewBatchRenderer::render(cropOnDevice, params)[0].to(torch::kFloat);
  }

  // Normalisation of §1.4 and the 3-channel copy A2J reads.
  torch::Tensor a2jInput(const torch::Tensor& viewsMm, const HandCrop& crop) const {
    const double zc = crop.centreUvd.z(), half = crop.cubeMm.z() / 2;
    const torch::Tensor filled = torch::where(viewsMm < 1e-3, torch::full_like(viewsMm, zc + half), viewsMm);
    return ((filled - zc) / half).unsqueeze(1).expand({-1, 3, -1, -1}).contiguous();
  }

  std::vector<double> logitsOf(const torch::Tensor& logits) const {
    const torch::Tensor cpu = logits.to(torch::kCPU, torch::kDouble).contiguous();
    return std::vector<double>(cpu.data_ptr<double>(), cpu.data_ptr<double>() + cpu.numel());
  }

  std::vector<ViewJoints> mapJoints(const torch::Tensor& joints, const ViewGeometry& geometry,
                                    const std::vector<int>& views) const {
    const torch::Tensor cpu = joints.to(torch::kCPU, torch::kDouble).contiguous();  // (V, J, 3)
    const auto a = cpu.accessor<double, 3>();
    std::vector<ViewJoints> out(views.size());
    for (size_t k = 0; k < views.size(); ++k) {
      const Eigen::Index j = cpu.size(1);
      out[k].uvdCrop.resize(j, 3);
      out[k].xyzMm.resize(j, 3);
      for (Eigen::Index i = 0; i < j; ++i) {
        const Eigen::Vector3d uvd(a[k][i][0], a[k][i][1], a[k][i][2]);
        out[k].uvdCrop.row(i) = uvd.transpose();
        out[k].xyzMm.row(i) = geometry.cropToOriginalXyz(views[k], uvd).transpose();
      }
    }
    return out;
  }

  // On the CPU, A2J runs one view at a time: a 25-view batch spills the caches (2.6x slower per view on
  // our 2-core machine) and a fixed batch shape makes every view's numbers independent of the others,
  // so estimate() and analyze() agree exactly. On CUDA the whole batch goes at once.
  nn::A2JOutput a2j(const torch::Tensor& input) const {
    if (device.is_cuda() || input.size(0) == 1) return nets.a2j->forward(input);
    std::vector<torch::Tensor> cls, reg, dep, joints;
    for (const torch::Tensor& view : input.split(1)) {
      nn::A2JOutput out = nets.a2j->forward(view);
      cls.push_back(out.classification);
      reg.push_back(out.regression);
      dep.push_back(out.depth);
      joints.push_back(out.joints);
    }
    nn::A2JOutput out;
    out.classification = torch::cat(cls);
    out.regression = torch::cat(reg);
    out.depth = torch::cat(dep);
    out.joints = torch::cat(joints);
    return out;
  }

  // Every parameter and buffer of the networks, as handles: moving a module (to(), set_data()) keeps a
  // tensor's handle and changes its address. Walking the modules for them costs ~0.2 ms, a sizeable
  // share of a batch-1 frame on the GPU; reading 500 addresses from this list does not.
  std::vector<torch::Tensor> weights;
  void collectWeights() {
    using Net = const torch::nn::Module*;
    for (Net net : {static_cast<Net>(nets.a2j.get()), static_cast<Net>(nets.teacher.get()),
                    static_cast<Net>(nets.student ? nets.student.get() : nullptr)}) {
      if (!net) continue;
      for (const torch::Tensor& t : net->parameters()) weights.push_back(t);
      for (const torch::Tensor& t : net->buffers()) weights.push_back(t);
    }
  }

  // A captured graph and the folded copies read the weights where they were: a key that changes whenever
  // any of them moves (another device, another memory layout) makes the next batch capture or fold afresh.
  std::string weightsAddress() const {
    std::uint64_t h = 1469598103934665603ull;
    for (const torch::Tensor& t : weights) h = (h ^ reinterpret_cast<std::uintptr_t>(t.data_ptr())) * 1099511628211ull;
    return std::to_string(h);
  }

  CudaGraphCache::Pending queueBatch(const std::vector<torch::Tensor>& inputs, const SelectionOptions& options,
                                     c10::ScalarType dtype, bool channelsLast, int lane) const;

  torch::Tensor studentLogits(const torch::Tensor& cropOnDevice) const {
    return nets.student->forwardCrops(cropOnDevice);
  }

  // The same through the folded ResNet (eval mode: no dropout before the last fc).
  torch::Tensor studentLogits(const torch::Tensor& cropsMm, const nn::FoldedResNet& resnet) const {
    const torch::Tensor input = nn::StudentConfidenceNetImpl::inputFromCrops(cropsMm);
    const torch::nn::Linear& head = nets.student->head();
    return torch::linear(resnet.classify(resnet.forward(input).x4), head->weight, head->bias);
  }
};

Pipeline::Pipeline(std::shared_ptr<const ModelBundle> bundle, Device device, Precision batchPrecision)
    : bundle_(std::move(bundle)),
      device_(device),
      precision_(device == Device::Cuda ? batchPrecision : Precision::Float32) {
  if (!bundle_) throw Error("the pipeline needs a model bundle");
  if (device == Device::Cuda && !cudaUsable()) {
    throw Error("CUDA was asked for, but this build or machine has no usable GPU (use --device cpu)");
  }
  if (device == Device::Cpu && torch::get_num_threads() < static_cast<int>(std::thread::hardware_concurrency())) {
    torch::set_num_threads(static_cast<int>(std::thread::hardware_concurrency()));
  }
  const torch::Device torchDevice = device == Device::Cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
  nn::ModelNetworks& nets = bundle_->networks();
  nets.a2j->to(torchDevice);
  nets.teacher->to(torchDevice);
  if (nets.student) nets.student->to(torchDevice);
  impl_ = std::unique_ptr<Impl>(new Impl(nets, torchDevice));
  impl_->collectWeights();
}

void Pipeline::setCudaGraphs(bool on) {
  impl_->graphs.setEnabled(on);
  // Graphs mean fixed shapes, for which cuDNN's one-off search for the fastest algorithm pays back.
  if (on && device_ == Device::Cuda) at::globalContext().setBenchmarkCuDNN(true);
}

bool Pipeline::cudaGraphs() const { return impl_->graphs.enabled() && device_ == Device::Cuda; }

void Pipeline::setFusedConvolutions(bool on) { impl_->fuse = on; }

bool Pipeline::fusedConvolutions() const { return impl_->fuse && device_ == Device::Cuda; }

void Pipeline::setChannelsLast(bool on) {
  if (device_ != Device::Cuda) return;
  const nn::ModelNetworks& nets = impl_->nets;
  std::vector<torch::Tensor> params = nets.a2j->parameters();
  if (nets.student) {
    for (const torch::Tensor& p : nets.student->parameters()) params.push_back(p);
  }
  torch::NoGradGuard noGrad;
  for (torch::Tensor& p : params) {
    if (p.dim() == 4) p.set_data(p.contiguous(on ? torch::MemoryFormat::ChannelsLast : torch::MemoryFormat::Contiguous));
  }
  channelsLast_ = on;
}

Pipeline::~Pipeline() = default;

void Pipeline::setCpuThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

FrameAnalysis Pipeline::analyze(const DepthFrame& frame, const Eigen::Vector3d& centreUvd) const {
  const auto start = std::chrono::steady_clock::now();
  const HandCrop crop = HandCrop::fromFrame(frame, centreUvd, bundle_->info().cubeMm);
  const double cropMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  FrameAnalysis analysis = analyze(crop, frame.intrinsics);
  analysis.timings.cropMs = cropMs;
  return analysis;
}

FrameAnalysis Pipeline::analyze(const HandCrop& crop, const CameraIntrinsics& intrinsics) const {
  torch::InferenceMode inference;
  const Impl& m = *impl_;
  FrameAnalysis a;
  a.crop = crop;
  a.intrinsics = intrinsics;
  const ViewGeometry geometry(crop, intrinsics, m.rig);
  const std::vector<int> all = VirtualCameraRig::uniformSubset(25);
  const torch::Tensor cropOnDevice = m.cropTensor(crop);

  torch::Tensor viewsMm;
  {
    Impl::Stage stage(m, a.timings.renderMs);
    viewsMm = m.render(geometry, all, cropOnDevice);
  }
  nn::A2JOutput heads;
  {
    Impl::Stage stage(m, a.timings.a2jMs);
    heads = m.a2j(m.a2jInput(viewsMm, crop));
  }
  {
    Impl::Stage stage(m, a.timings.teacherMs);
    const torch::Tensor cls = heads.classification.unsqueeze(0), reg = heads.regression.unsqueeze(0),
                        dep = heads.depth.unsqueeze(0);
    a.teacherLogits = m.logitsOf(m.nets.teacher->forward(cls, reg, dep).logits);
    for (int n : {1, 3, 9, 15}) {
      const std::vector<int> subset = VirtualCameraRig::uniformSubset(n);
      const torch::Tensor index = torch::tensor(std::vector<std::int64_t>(subset.begin(), subset.end()),
                                                torch::TensorOptions().dtype(torch::kLong).device(m.device));
      a.uniformTeacherLogits[n] = m.logitsOf(
          m.nets.teacher->forward(cls.index_select(1, index), reg.index_select(1, index), dep.index_select(1, index)).logits);
    }
    a.uniformTeacherLogits[25] = a.teacherLogits;
  }
  if (m.nets.student) {
    Impl::Stage stage(m, a.timings.studentMs);
    a.studentLogits = m.logitsOf(m.studentLogits(cropOnDevice));
  }
  {
    Impl::Stage stage(m, a.timings.fusionMs);
    a.views = m.mapJoints(heads.joints, geometry, all);
    const torch::Tensor views = viewsMm.to(torch::kCPU, torch::kInt).contiguous();
    a.renderedViewsMm.assign(views.data_ptr<int>(), views.data_ptr<int>() + views.numel());
  }
  return a;
}

Estimate Pipeline::estimate(const HandCrop& crop, const CameraIntrinsics& intrinsics, const SelectionOptions& options,
                            StageTimings* timings) const {
  options.validate();
  if (options.selector == Selector::Teacher || options.selector == Selector::Random) {
    const FrameAnalysis analysis = analyze(crop, intrinsics);
    if (timings) *timings = analysis.timings;
    return select(analysis, options);
  }
  if (options.selector == Selector::Student && !impl_->nets.student) {
    throw Error("this model has no student network: use the teacher or uniform selector");
  }
  torch::InferenceMode inference;
  const Impl& m = *impl_;
  StageTimings local;
  StageTimings& t = timings ? *timings : local;
  t = StageTimings();
  const ViewGeometry geometry(crop, intrinsics, m.rig);
  const torch::Tensor cropOnDevice = m.cropTensor(crop);

  Estimate estimate;
  std::vector<double> logits;  // aligned with estimate.views
  if (options.selector == Selector::Student) {
    Impl::Stage stage(m, t.studentMs);
    const std::vector<double> all = m.logitsOf(m.studentLogits(cropOnDevice));
    estimate.views = topK(all, options.views);
    for (int v : estimate.views) logits.push_back(all[v]);
  } else {
    estimate.views = VirtualCameraRig::uniformSubset(options.views);
  }
  torch::Tensor viewsMm;
  {
    Impl::Stage stage(m, t.renderMs);
    viewsMm = m.render(geometry, estimate.views, cropOnDevice);
  }
  nn::A2JOutput heads;
  {
    Impl::Stage stage(m, t.a2jMs);
    heads = m.a2j(m.a2jInput(viewsMm, crop));
  }
  if (options.selector == Selector::Uniform && options.fusion == Fusion::Confidence) {
    Impl::Stage stage(m, t.teacherMs);
    logits = m.logitsOf(m.nets.teacher
                            ->forward(heads.classification.unsqueeze(0), heads.regression.unsqueeze(0),
                                      heads.depth.unsqueeze(0))
                            .logits);
  }
  Impl::Stage stage(m, t.fusionMs);
  const std::vector<ViewJoints> joints = m.mapJoints(heads.joints, geometry, estimate.views);
  if (options.fusion == Fusion::Mean) {
    estimate.weights.assign(estimate.views.size(), 1.0 / static_cast<double>(estimate.views.size()));
  } else {
    std::vector<int> local(logits.size());
    for (size_t i = 0; i < local.size(); ++i) local[i] = static_cast<int>(i);
    estimate.weights = softmaxOver(logits, local);
  }
  estimate.xyzMm = Eigen::MatrixX3d::Zero(joints[0].xyzMm.rows(), 3);
  for (size_t k = 0; k < joints.size(); ++k) estimate.xyzMm += estimate.weights[k] * joints[k].xyzMm;
  return estimate;
}

struct BatchInFlight::State {
  std::vector<Estimate> estimates;  // done already (the CPU, random selection)
  std::optional<CudaGraphCache::Pending> pending;
  std::vector<torch::Tensor> inputs;  // on the host, for an fp32 rerun
  SelectionOptions options;
  c10::ScalarType dtype = torch::kFloat;
  int lane = 0;
};

BatchInFlight::BatchInFlight() = default;
BatchInFlight::~BatchInFlight() = default;
BatchInFlight::BatchInFlight(BatchInFlight&&) noexcept = default;
BatchInFlight& BatchInFlight::operator=(BatchInFlight&&) noexcept = default;

// Device side: views chosen, rendered, A2J, teacher, fusion, queued on `lane` (see CudaGraphCache::start).
// The download holds (fused joints, weights, views) per frame.
CudaGraphCache::Pending Pipeline::Impl::queueBatch(const std::vector<torch::Tensor>& inputs,
                                                   const SelectionOptions& options, c10::ScalarType dtype,
                                                   bool channelsLast, int lane) const {
  // Only A2J runs in the batch precision. The student and the teacher stay in fp32: they decide which views
  // are fused, and a confidence rounded differently can swap a view for another, millimetres away (in bf16
  // the teacher's swaps made teacher-3 differ from fp32 by 0.13 mm on average), while they cost little.
  const std::int64_t frames = inputs[0].size(0), joints = nets.a2j->jointCount();
  const bool student = options.selector == Selector::Student;
  const std::string address = weightsAddress();
  try {
    const Impl::Folded* folded = fuse ? &foldedFor(address, dtype, channelsLast) : nullptr;
    const CudaGraphCache::Computation compute = [&, dtype, folded](const std::vector<torch::Tensor>& in) {
      const torch::Tensor &cropsMm = in[0], &depth = in[1], &allParams = in[2];
      torch::Tensor index, studentTop;
      if (student) {
        const torch::Tensor logits =
            folded ? studentLogits(cropsMm, *folded->student) : studentLogits(cropsMm);
        std::tie(studentTop, index) = logits.topk(options.views, 1);
      } else {
        index = in[3];
      }
      const std::int64_t n = index.size(1);
      const torch::Tensor params = allParams.gather(1, index.unsqueeze(-1).expand({frames, n, allParams.size(2)}));
      const batch::ViewBatchGeometry geometry{params.to(torch::kFloat), depth.select(1, 0), depth.select(1, 1)};
      const torch::Tensor viewsMm = ViewBatchRenderer::render(cropsMm, params).to(torch::kFloat);
      const bool needTeacher = options.selector == Selector::Teacher ||
                               (options.selector == Selector::Uniform && options.fusion == Fusion::Confidence);
      torch::Tensor cropJoints, teacherLogits;
      if (folded) {
        const nn::DecodedHeads heads = folded->a2j->forward(batch::normalisedViews(viewsMm, geometry), needTeacher);
        cropJoints = heads.joints;
        if (needTeacher) teacherLogits = nets.teacher->forwardMaps(heads.teacherMaps, frames, n).logits;
      } else {
        nn::A2JOutput heads;
        {
          AutocastScope scope(true, dtype);
          heads = nets.a2j->forward(batch::normalisedViews(viewsMm, geometry));
        }
        cropJoints = heads.joints;
        if (needTeacher) {
          teacherLogits = nets.teacher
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
      const torch::Tensor weights = options.fusion == Fusion::Mean
                                        ? torch::full({frames, options.views}, 1.0 / options.views, xyz.options())
                                        : torch::softmax(chosenLogits, 1);
      // One tensor, so that the results come back in one copy (each blocking download is one more wait).
      const torch::Tensor fused = (weights.view({frames, options.views, 1, 1}) * xyz).sum(1).view({frames, -1});
      return std::vector<torch::Tensor>{torch::cat({fused, weights, index.to(torch::kFloat)}, 1)};
    };
    const std::string key = graphs.enabled() ? selectorName(options.selector) + "/" + std::to_string(options.views) +
                                                     "/" + fusionName(options.fusion) + "/" + address + "/" +
                                                     c10::toString(dtype) +
                                                     (folded ? "/folded " + std::to_string(folded->generation) : "")
                                               : std::string();
    return graphs.start(key, inputs, device, compute, lane);
  } catch (const c10::OutOfMemoryError& e) {
    // A batch too large for the card: the graphs' memory pools and LibTorch's cached blocks, most of what was
    // in use, go back, and the caller learns that smaller batches may fit.
    graphs.clear();
    const std::string why = e.what_without_backtrace();
    throw GpuMemoryError("a batch of " + std::to_string(frames) + " frames does not fit in the GPU's memory (" +
                         why.substr(0, why.find(" Including")) + ")");
  }
}

std::vector<Estimate> Pipeline::estimateBatch(const std::vector<HandCrop>& crops,
                                              const std::vector<CameraIntrinsics>& intrinsics,
                                              const SelectionOptions& options) const {
  BatchInFlight batch = startBatch(crops, intrinsics, options);
  return finishBatch(batch);
}

void Pipeline::setBatchesInFlight(int batches) {
  if (batches < 1 || batches > 8) throw Error("batches in flight: 1 to 8, not " + std::to_string(batches));
  impl_->lanes = batches;
}

// The CPU finishes each batch in startBatch: one is all it ever has.
int Pipeline::batchesInFlight() const { return device_ == Device::Cuda ? impl_->lanes : 1; }

BatchInFlight Pipeline::startBatch(const std::vector<HandCrop>& crops, const std::vector<CameraIntrinsics>& intrinsics,
                                   const SelectionOptions& options) const {
  options.validate();
  if (crops.size() != intrinsics.size()) throw Error("a batch needs one camera per crop");
  BatchInFlight batch;
  batch.state_ = std::make_unique<BatchInFlight::State>();
  BatchInFlight::State& state = *batch.state_;
  state.options = options;
  if (crops.empty()) return batch;
  if (!impl_->device.is_cuda() || options.selector == Selector::Random) {
    for (size_t f = 0; f < crops.size(); ++f) state.estimates.push_back(estimate(crops[f], intrinsics[f], options));
    return batch;
  }
  if (options.selector == Selector::Student && !impl_->nets.student) {
    throw Error("this model has no student network: use the teacher or uniform selector");
  }
  torch::InferenceMode inference;
  const std::int64_t frames = static_cast<std::int64_t>(crops.size()), size = HandCrop::kSize;
  const c10::ScalarType half = precision_ == Precision::BFloat16  ? torch::kBFloat16
                               : precision_ == Precision::Float16 ? torch::kHalf
                                                                  : torch::kFloat;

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
    geometries.emplace_back(c, intrinsics[static_cast<size_t>(f)], impl_->rig);
  }
  std::vector<torch::Tensor> inputs = {
      hostCrops, hostDepth,
      ViewBatchRenderer::renderParams(geometries, VirtualCameraRig::uniformSubset(25)).pin_memory()};
  const bool student = options.selector == Selector::Student;
  if (!student) {
    const std::vector<int> subset =
        VirtualCameraRig::uniformSubset(options.selector == Selector::Uniform ? options.views : 25);
    inputs.push_back(torch::tensor(std::vector<std::int64_t>(subset.begin(), subset.end()), torch::kLong)
                         .unsqueeze(0)
                         .expand({frames, -1})
                         .contiguous()
                         .pin_memory());
  }

  state.inputs = std::move(inputs);
  state.dtype = half;
  state.lane = impl_->nextLane.fetch_add(1) % impl_->lanes;
  state.pending = impl_->queueBatch(state.inputs, options, half, channelsLast_, state.lane);
  return batch;
}

std::vector<Estimate> Pipeline::finishBatch(BatchInFlight& batch) const {
  if (!batch.state_) throw Error("finishBatch: a batch that was finished already, or never started");
  const std::unique_ptr<BatchInFlight::State> state = std::move(batch.state_);
  if (!state->pending) return std::move(state->estimates);
  torch::InferenceMode inference;
  const SelectionOptions& options = state->options;
  // Per frame: the fused joints (x, y, z each), the N views' weights, the N views.
  torch::Tensor results = state->pending->wait()[0];
  const std::int64_t frames = results.size(0), joints = impl_->nets.a2j->jointCount(), jointValues = joints * 3;
  // fp16 tops out at 65504: weights or a depth range unlike the training data's could overflow it, and the
  // poses would come back NaN. Such a batch runs again in fp32.
  if (state->dtype == torch::kHalf && !torch::isfinite(results).all().item<bool>()) {
    static std::atomic<bool> told{false};
    if (!told.exchange(true)) {
      Log::warning("fp16 overflowed in a batch of " + std::to_string(frames) +
                   " frames; such batches are rerun in fp32 (--precision fp32 or bf16 avoids the rerun)");
    }
    results = impl_->queueBatch(state->inputs, options, torch::kFloat, channelsLast_, state->lane).wait()[0];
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
