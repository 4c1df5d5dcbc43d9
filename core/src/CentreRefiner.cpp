// DeepPrior++-style centre refinement; what it is trained on and how well it does: docs/hand-locator.md.
#include "hv/core/CentreRefiner.h"

#include "SafetensorsFile.h"
#include "hv/core/Error.h"
#include "nn/CentreRefinerNetwork.h"
#include "nn/ModuleWeights.h"

#include <torch/nn/functional/activation.h>
#include <torch/torch.h>
#include <algorithm>
#include <cmath>

namespace hv {

CentreNetImpl::CentreNetImpl() {
  namespace tn = torch::nn;
  conv1 = register_module("conv1", tn::Conv2d(tn::Conv2dOptions(1, 8, 5).stride(2).padding(2)));
  conv2 = register_module("conv2", tn::Conv2d(tn::Conv2dOptions(8, 16, 3).stride(2).padding(1)));
  conv3 = register_module("conv3", tn::Conv2d(tn::Conv2dOptions(16, 32, 3).stride(2).padding(1)));
  conv4 = register_module("conv4", tn::Conv2d(tn::Conv2dOptions(32, 32, 3).stride(2).padding(1)));
  const int side = CentreRefiner::kInputSize / 16;
  fc1 = register_module("fc1", tn::Linear(32 * side * side, 128));
  fc2 = register_module("fc2", tn::Linear(128, 3));
}

torch::Tensor CentreNetImpl::forward(const torch::Tensor& input) {
  torch::Tensor x = torch::relu(conv1(input));
  x = torch::relu(conv2(x));
  x = torch::relu(conv3(x));
  x = torch::relu(conv4(x));
  x = torch::relu(fc1(x.flatten(1)));
  return fc2(x);
}

CentreRefiner::CentreRefiner() : network_(std::make_unique<Network>()) {}
CentreRefiner::~CentreRefiner() = default;

std::shared_ptr<CentreRefiner> CentreRefiner::createRandom(double cubeMm, int iterations, std::uint64_t seed) {
  if (!(cubeMm > 0) || iterations < 1) throw Error("a centre refiner needs a positive cube and at least one iteration");
  torch::manual_seed(seed);
  std::shared_ptr<CentreRefiner> r(new CentreRefiner());
  r->cubeMm_ = cubeMm;
  r->iterations_ = iterations;
  r->network_->net->eval();
  return r;
}

std::shared_ptr<CentreRefiner> CentreRefiner::load(const std::string& path) {
  const SafetensorsFile file = SafetensorsFile::read(path);
  std::shared_ptr<CentreRefiner> r(new CentreRefiner());
  const auto number = [&](const std::string& key) {
    const auto it = file.metadata().find(key);
    if (it == file.metadata().end()) throw Error(path + ": metadata has no '" + key + "'");
    try {
      size_t used = 0;
      const double v = std::stod(it->second, &used);
      if (used != it->second.size() || !(v > 0)) throw std::invalid_argument(key);
      return v;
    } catch (const std::logic_error&) {
      throw Error(path + ": metadata '" + key + "' must be a positive number, not '" + it->second + "'");
    }
  };
  if (number("input_size") != kInputSize) {
    throw Error(path + ": a centre refiner for " + std::to_string(kInputSize) + " x " + std::to_string(kInputSize) +
                " crops, not " + file.metadata().at("input_size"));
  }
  r->cubeMm_ = number("cube_mm");
  r->iterations_ = static_cast<int>(number("iterations"));
  nn::loadModuleState(*r->network_->net, file, "");
  r->network_->net->eval();
  return r;
}

void CentreRefiner::save(const std::string& path, bool halfPrecision) const {
  std::map<std::string, std::string> metadata = {{"producer", "HandView"},
                                                 {"network", "centre-refiner"},
                                                 {"input_size", std::to_string(kInputSize)},
                                                 {"cube_mm", std::to_string(cubeMm_)},
                                                 {"iterations", std::to_string(iterations_)}};
  SafetensorsFile::write(path, nn::moduleState(*network_->net, ""), metadata, halfPrecision ? at::kHalf : at::kFloat);
}

std::int64_t CentreRefiner::parameterCount() const {
  std::int64_t n = 0;
  for (const auto& p : network_->net->parameters()) n += p.numel();
  return n;
}

std::vector<float> CentreRefiner::input(const DepthFrame& frame, const Eigen::Vector3d& centreUvd, double cubeMm) {
  const CameraIntrinsics& K = frame.intrinsics;
  std::vector<float> out(static_cast<size_t>(kInputSize) * kInputSize, 1.0f);
  const double z = centreUvd.z();
  if (!(z > 1) || !centreUvd.allFinite()) return out;
  const double half = cubeMm / 2, stepU = cubeMm / kInputSize * K.fx / z, stepV = cubeMm / kInputSize * K.fy / z;
  const int w = frame.width(), h = frame.height();
  for (int i = 0; i < kInputSize; ++i) {
    const int v = static_cast<int>(std::floor(centreUvd.y() + (i + 0.5 - kInputSize / 2.0) * stepV));
    if (v < 0 || v >= h) continue;
    for (int j = 0; j < kInputSize; ++j) {
      const int u = static_cast<int>(std::floor(centreUvd.x() + (j + 0.5 - kInputSize / 2.0) * stepU));
      if (u < 0 || u >= w) continue;
      const float d = frame.depthMm[static_cast<size_t>(v) * w + u];
      if (d <= 0) continue;
      out[static_cast<size_t>(i) * kInputSize + j] = static_cast<float>(std::clamp((d - z) / half, -1.0, 1.0));
    }
  }
  return out;
}

Eigen::MatrixX3d CentreRefiner::offsetsMm(const std::vector<float>& inputs, int count) const {
  if (inputs.size() != static_cast<size_t>(count) * kInputSize * kInputSize) {
    throw Error("centre refiner: " + std::to_string(inputs.size()) + " input values for " + std::to_string(count) +
                " crops");
  }
  torch::NoGradGuard noGrad;
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(inputs.data()), {count, 1, kInputSize, kInputSize}, torch::kFloat);
  const torch::Tensor y = network_->net->forward(x).contiguous();
  const float* p = y.data_ptr<float>();
  Eigen::MatrixX3d out(count, 3);
  for (int b = 0; b < count; ++b) {
    for (int k = 0; k < 3; ++k) out(b, k) = p[b * 3 + k] * cubeMm_ / 2;
  }
  return out;
}

Eigen::Vector3d CentreRefiner::refine(const DepthFrame& frame, const Eigen::Vector3d& coarseUvd, int iterations) const {
  const CameraIntrinsics& K = frame.intrinsics;
  Eigen::Vector3d uvd = coarseUvd;
  for (int it = 0; it < (iterations < 0 ? iterations_ : iterations); ++it) {
    const Eigen::Vector3d offset = offsetsMm(input(frame, uvd, cubeMm_), 1).row(0).transpose();
    const Eigen::Vector3d moved = K.xyzToUvd(K.uvdToXyz(uvd) + offset);
    // A centre far outside the image or the sensor's range is no hand: keep the last one.
    const bool sane = moved.allFinite() && moved.z() > 100 && moved.z() < 5000 && moved.x() > -K.width / 2.0 &&
                      moved.x() < 1.5 * K.width && moved.y() > -K.height / 2.0 && moved.y() < 1.5 * K.height;
    if (!sane) break;
    uvd = moved;
  }
  return uvd;
}

}  // namespace hv
