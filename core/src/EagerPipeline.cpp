// The eager inference path of Pipeline on LibTorch (CPU or CUDA), stage by stage with timings.
#include "EagerPipeline.h"

#include "ViewBatchRenderer.h"
#include "hv/core/Error.h"
#include "hv/core/ViewGeometry.h"
#include "nn/ModelNetworks.h"

#include <torch/cuda.h>
#include <torch/torch.h>
#include <chrono>

namespace hv {
namespace {

// Wall time of one stage; on CUDA the stage is synchronised first so that the time is its own.
class Stage {
 public:
  Stage(const c10::Device& device, double& ms)
      : cuda_(device.is_cuda()), ms_(ms), start_(std::chrono::steady_clock::now()) {}
  ~Stage() {
    if (cuda_) torch::cuda::synchronize();
    ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool cuda_;
  double& ms_;
  std::chrono::steady_clock::time_point start_;
};

torch::Tensor cropTensor(const HandCrop& crop, const c10::Device& device) {
  // from_blob wants a writable pointer; nothing here writes through it.
  return torch::from_blob(const_cast<float*>(crop.depthMm.data()), {1, HandCrop::kSize, HandCrop::kSize}, torch::kFloat)
      .to(device);
}

// Renders `views` of the crop: (V, 176, 176) depth in mm as float.
torch::Tensor render(const ViewGeometry& geometry, const std::vector<int>& views, const torch::Tensor& cropOnDevice) {
  const torch::Tensor params = ViewBatchRenderer::renderParams({geometry}, views).to(cropOnDevice.device());
  return ViewBatchRenderer::render(cropOnDevice, params)[0].to(torch::kFloat);
}

// Normalisation of §1.4 and the 3-channel copy A2J reads.
torch::Tensor a2jInput(const torch::Tensor& viewsMm, const HandCrop& crop) {
  const double zc = crop.centreUvd.z(), half = crop.cubeMm.z() / 2;
  const torch::Tensor filled = torch::where(viewsMm < 1e-3, torch::full_like(viewsMm, zc + half), viewsMm);
  return ((filled - zc) / half).unsqueeze(1).expand({-1, 3, -1, -1}).contiguous();
}

std::vector<double> logitsOf(const torch::Tensor& logits) {
  const torch::Tensor cpu = logits.to(torch::kCPU, torch::kDouble).contiguous();
  return std::vector<double>(cpu.data_ptr<double>(), cpu.data_ptr<double>() + cpu.numel());
}

std::vector<ViewJoints> mapJoints(const torch::Tensor& joints, const ViewGeometry& geometry,
                                  const std::vector<int>& views) {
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

// On the CPU, A2J runs one view at a time: a 25-view batch spills the caches (slower per view,
// docs/performance.md) and a fixed batch shape makes every view's numbers independent of the others,
// so estimate() and analyze() agree exactly. On CUDA the whole batch goes at once.
nn::A2JOutput a2j(nn::A2J& net, const torch::Tensor& input) {
  if (input.is_cuda() || input.size(0) == 1) return net->forward(input);
  std::vector<torch::Tensor> cls, reg, dep, joints;
  for (const torch::Tensor& view : input.split(1)) {
    nn::A2JOutput out = net->forward(view);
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

}  // namespace

EagerPipeline::EagerPipeline(nn::ModelNetworks& networks, const c10::Device& device)
    : nets_(networks), device_(device) {}

FrameAnalysis EagerPipeline::analyze(const HandCrop& crop, const CameraIntrinsics& intrinsics) const {
  torch::InferenceMode inference;
  FrameAnalysis a;
  a.crop = crop;
  a.intrinsics = intrinsics;
  const ViewGeometry geometry(crop, intrinsics, rig_);
  const std::vector<int> all = VirtualCameraRig::uniformSubset(25);
  const torch::Tensor cropOnDevice = cropTensor(crop, device_);

  torch::Tensor viewsMm;
  {
    Stage stage(device_, a.timings.renderMs);
    viewsMm = render(geometry, all, cropOnDevice);
  }
  nn::A2JOutput heads;
  {
    Stage stage(device_, a.timings.a2jMs);
    heads = a2j(nets_.a2j, a2jInput(viewsMm, crop));
  }
  {
    Stage stage(device_, a.timings.teacherMs);
    const torch::Tensor cls = heads.classification.unsqueeze(0), reg = heads.regression.unsqueeze(0),
                        dep = heads.depth.unsqueeze(0);
    a.teacherLogits = logitsOf(nets_.teacher->forward(cls, reg, dep).logits);
    for (int n : {1, 3, 9, 15}) {
      const std::vector<int> subset = VirtualCameraRig::uniformSubset(n);
      const torch::Tensor index = torch::tensor(std::vector<std::int64_t>(subset.begin(), subset.end()),
                                                torch::TensorOptions().dtype(torch::kLong).device(device_));
      a.uniformTeacherLogits[n] = logitsOf(
          nets_.teacher->forward(cls.index_select(1, index), reg.index_select(1, index), dep.index_select(1, index))
              .logits);
    }
    a.uniformTeacherLogits[25] = a.teacherLogits;
  }
  if (nets_.student) {
    Stage stage(device_, a.timings.studentMs);
    a.studentLogits = logitsOf(nets_.student->forwardCrops(cropOnDevice));
  }
  {
    Stage stage(device_, a.timings.fusionMs);
    a.views = mapJoints(heads.joints, geometry, all);
    const torch::Tensor views = viewsMm.to(torch::kCPU, torch::kInt).contiguous();
    a.renderedViewsMm.assign(views.data_ptr<int>(), views.data_ptr<int>() + views.numel());
  }
  return a;
}

Estimate EagerPipeline::estimate(const HandCrop& crop, const CameraIntrinsics& intrinsics,
                                 const SelectionOptions& options, StageTimings* timings) const {
  options.validate();
  if (options.selector == Selector::Teacher || options.selector == Selector::Random) {
    const FrameAnalysis analysis = analyze(crop, intrinsics);
    if (timings) *timings = analysis.timings;
    return select(analysis, options);
  }
  if (options.selector == Selector::Student && !nets_.student) {
    throw Error("this model has no student network: use the teacher or uniform selector");
  }
  torch::InferenceMode inference;
  StageTimings local;
  StageTimings& t = timings ? *timings : local;
  t = StageTimings();
  const ViewGeometry geometry(crop, intrinsics, rig_);
  const torch::Tensor cropOnDevice = cropTensor(crop, device_);

  Estimate estimate;
  std::vector<double> logits;  // aligned with estimate.views
  if (options.selector == Selector::Student) {
    Stage stage(device_, t.studentMs);
    const std::vector<double> all = logitsOf(nets_.student->forwardCrops(cropOnDevice));
    estimate.views = topK(all, options.views);
    for (int v : estimate.views) logits.push_back(all[v]);
  } else {
    estimate.views = VirtualCameraRig::uniformSubset(options.views);
  }
  torch::Tensor viewsMm;
  {
    Stage stage(device_, t.renderMs);
    viewsMm = render(geometry, estimate.views, cropOnDevice);
  }
  nn::A2JOutput heads;
  {
    Stage stage(device_, t.a2jMs);
    heads = a2j(nets_.a2j, a2jInput(viewsMm, crop));
  }
  if (options.selector == Selector::Uniform && options.fusion == Fusion::Confidence) {
    Stage stage(device_, t.teacherMs);
    logits = logitsOf(
        nets_.teacher
            ->forward(heads.classification.unsqueeze(0), heads.regression.unsqueeze(0), heads.depth.unsqueeze(0))
            .logits);
  }
  Stage stage(device_, t.fusionMs);
  std::vector<Eigen::MatrixX3d> xyzMm;
  for (ViewJoints& view : mapJoints(heads.joints, geometry, estimate.views)) xyzMm.push_back(std::move(view.xyzMm));
  estimate.weights = fusionWeights(options.fusion, options.views, logits);
  estimate.xyzMm = fuseJoints(xyzMm, estimate.weights);
  return estimate;
}

}  // namespace hv
