// The trainer's batching and augmentation.
#include "train/TrainingBatch.h"

#include "SeedMix.h"
#include "ViewBatchRenderer.h"
#include "hv/core/Error.h"
#include "hv/core/ViewGeometry.h"

#include <torch/torch.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

namespace hv {

namespace {
constexpr int kViews = VirtualCameraRig::kGridViews;
}

TrainingBatcher::TrainingBatcher(TrainingAugmentation augmentation, std::int64_t joints, const c10::Device& device)
    : augmentation_(augmentation), joints_(joints), device_(device) {}

TrainingBatch TrainingBatcher::make(const TrainingSet& set, const std::vector<int>& frames, bool augment,
                                    std::uint64_t seed) const {
  TrainingBatch b;
  b.frames = static_cast<std::int64_t>(frames.size());
  const std::int64_t j = joints_;
  std::vector<ViewGeometry> geometries;
  torch::Tensor crops = torch::empty({b.frames, HandCrop::kSize, HandCrop::kSize}, torch::kFloat);
  torch::Tensor zc = torch::empty({b.frames}, torch::kFloat), half = torch::empty({b.frames}, torch::kFloat);
  torch::Tensor gt = torch::empty({b.frames, j, 3}, torch::kDouble);
  for (std::int64_t f = 0; f < b.frames; ++f) {
    const TrainingSample& s = set[static_cast<size_t>(frames[f])];
    if (s.xyzMm.rows() != j) {
      throw Error("a training frame has " + std::to_string(s.xyzMm.rows()) + " joints, the model " + std::to_string(j));
    }
    geometries.emplace_back(s.crop, s.intrinsics, rig_);
    std::memcpy(crops[f].data_ptr<float>(), s.crop.depthMm.data(), sizeof(float) * s.crop.depthMm.size());
    zc[f] = static_cast<float>(s.crop.centreUvd.z());
    half[f] = static_cast<float>(s.crop.cubeMm.z() / 2);
    double* g = gt.data_ptr<double>() + f * j * 3;
    for (std::int64_t i = 0; i < j; ++i) {
      for (int k = 0; k < 3; ++k) g[i * 3 + k] = s.xyzMm(i, k);
    }
  }
  const torch::Tensor params = ViewBatchRenderer::renderParams(geometries, VirtualCameraRig::uniformSubset(kViews));
  torch::Tensor renderParams = params;
  const TrainingAugmentation& aug = augmentation_;
  if (augment && (aug.rotationDeg > 0 || aug.scaleMin != 1 || aug.scaleMax != 1)) {
    // The hand turned by A = sigma Rz(theta) about its centre: the views render R_v A, and the targets
    // are those of the turned joints, so prediction and fusion see a consistent, turned hand.
    renderParams = params.clone();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> angle(-aug.rotationDeg, aug.rotationDeg), scale(aug.scaleMin, aug.scaleMax);
    for (std::int64_t f = 0; f < b.frames; ++f) {
      const Eigen::Matrix3d a =
          scale(rng) * Eigen::AngleAxisd(angle(rng) * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d c = set[static_cast<size_t>(frames[f])].crop.centreXyzMm;
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> g(gt.data_ptr<double>() + f * j * 3, j, 3);
      g = ((g.rowwise() - c.transpose()) * a.transpose()).rowwise() + c.transpose();
      using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
      for (int v = 0; v < kViews; ++v) {
        Eigen::Map<RowMajor3> r(renderParams.data_ptr<double>() + (f * kViews + v) * 19);
        r = (r * a).eval();
      }
    }
  }
  if (augment && aug.depthSigmaMm > 0) {
    torch::Generator gen = at::detail::createCPUGenerator(seed ^ 0xdeadbeefull);
    crops = torch::where(crops > 0, crops + torch::randn(crops.sizes(), gen) * aug.depthSigmaMm, crops).clamp_min(0);
  }
  b.crops = crops.to(device_);
  b.geometry = {params.to(device_, torch::kFloat), zc.to(device_), half.to(device_)};
  b.renderParams = renderParams.to(device_);
  b.gtXyz = gt.to(device_, torch::kFloat);
  return b;
}

std::vector<int> TrainingBatcher::framesForStep(int step, size_t setSize, int batch, std::uint64_t seed) {
  const int perEpoch = std::max(1, static_cast<int>(setSize) / batch);
  const int epoch = step / perEpoch, position = step % perEpoch;
  std::vector<int> order(setSize);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(mixSeed(seed, static_cast<std::uint64_t>(epoch)));
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> frames;
  for (int k = 0; k < batch; ++k) frames.push_back(order[(static_cast<size_t>(position) * batch + k) % setSize]);
  return frames;
}

}  // namespace hv
