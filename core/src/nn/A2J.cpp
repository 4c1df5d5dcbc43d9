// A2J heads, flattening, anchors and decoding (method.md §4).
#include "nn/A2J.h"

#include <torch/nn/functional/activation.h>
#include <torch/nn/functional/dropout.h>
#include <torch/nn/init.h>

namespace hv::nn {

namespace F = torch::nn::functional;

A2JHeadImpl::A2JHeadImpl(std::int64_t inChannels, std::int64_t outChannels, std::int64_t width) {
  auto conv = [](std::int64_t in, std::int64_t out) {
    torch::nn::Conv2d c(torch::nn::Conv2dOptions(in, out, 3).padding(1).bias(true));
    torch::nn::init::xavier_normal_(c->weight);  // the official head initialisation
    return c;
  };
  conv1 = register_module("conv1", conv(inChannels, width));
  bn1 = register_module("bn1", torch::nn::BatchNorm2d(width));
  conv2 = register_module("conv2", conv(width, width));
  bn2 = register_module("bn2", torch::nn::BatchNorm2d(width));
  conv3 = register_module("conv3", conv(width, width));
  bn3 = register_module("bn3", torch::nn::BatchNorm2d(width));
  conv4 = register_module("conv4", conv(width, width));
  bn4 = register_module("bn4", torch::nn::BatchNorm2d(width));
  output = register_module("output", conv(width, outChannels));
}

torch::Tensor A2JHeadImpl::forward(torch::Tensor x) { return forwardWithActivations(std::move(x), nullptr, nullptr); }

torch::Tensor A2JHeadImpl::forwardWithActivations(torch::Tensor x, torch::Tensor* act1, torch::Tensor* act4) {
  x = F::relu(bn1(conv1(x)));
  if (act1) *act1 = x;
  x = F::relu(bn2(conv2(x)));
  x = F::relu(bn3(conv3(x)));
  x = F::relu(bn4(conv4(x)));
  if (act4) *act4 = x;
  return output(x);
}

A2JImpl::A2JImpl(std::int64_t joints, BackboneKind backbone, double dropout)
    : joints_(joints), dropout_(dropout), anchors_(makeAnchors()) {
  Backbone = register_module("Backbone", A2JBackbone(backbone));
  const std::int64_t x3 = Backbone->model->x3Channels(), x4 = Backbone->model->x4Channels();
  const std::int64_t width = backbone == BackboneKind::ResNet18Tiny ? 32 : 256;
  // Registration order = the official state-dict order: Backbone, regression, classification, depth.
  regressionModel = register_module("regressionModel", A2JHead(x4, kAnchorsPerCell * joints * 2, width));
  classificationModel = register_module("classificationModel", A2JHead(x3, kAnchorsPerCell * joints, width));
  DepthRegressionModel = register_module("DepthRegressionModel", A2JHead(x4, kAnchorsPerCell * joints, width));
}

torch::Tensor A2JImpl::makeAnchors() {
  const float P[4] = {2, 6, 10, 14};
  torch::Tensor anchors = torch::empty({kAnchorCount, 2}, torch::kFloat);
  auto a = anchors.accessor<float, 2>();
  for (int w = 0; w < kFeatureSize; ++w) {
    for (int h = 0; h < kFeatureSize; ++h) {
      for (int i = 0; i < 4; ++i) {
        for (int m = 0; m < 4; ++m) {
          const int n = (w * kFeatureSize + h) * kAnchorsPerCell + 4 * i + m;
          a[n][0] = 16.0f * h + P[i];
          a[n][1] = 16.0f * w + P[m];
        }
      }
    }
  }
  return anchors;
}

torch::Tensor A2JImpl::flattenHead(const torch::Tensor& raw, std::int64_t joints, std::int64_t components) {
  const std::int64_t b = raw.size(0);
  torch::Tensor t = raw.permute({0, 3, 2, 1}).contiguous();  // (B, W, H, C)
  return components == 1 ? t.view({b, -1, joints}) : t.view({b, -1, joints, components});
}

void A2JImpl::to(torch::Device device, torch::Dtype dtype, bool nonBlocking) {
  torch::nn::Module::to(device, dtype, nonBlocking);
  anchors_ = anchors_.to(device);
}

void A2JImpl::to(torch::Device device, bool nonBlocking) {
  torch::nn::Module::to(device, nonBlocking);
  anchors_ = anchors_.to(device);
}

A2JOutput A2JImpl::decode(torch::Tensor classification, torch::Tensor regression, torch::Tensor depth) const {
  // Heads run in bf16/fp16 under mixed precision; the sums run in fp32, where anchor + offset near 170 px
  // keeps sub-pixel resolution (bf16 would round it to whole pixels).
  if (classification.scalar_type() != torch::kDouble) {
    classification = classification.to(torch::kFloat);
    regression = regression.to(torch::kFloat);
    depth = depth.to(torch::kFloat);
  }
  A2JOutput out;
  const torch::Tensor anchors = anchors_.to(classification.device(), classification.scalar_type()).view({1, -1, 1, 2});
  const torch::Tensor p = torch::softmax(classification, 1);  // over the 1936 anchors
  out.anchorJoints = (p.unsqueeze(-1) * anchors).sum(1);      // (B, J, 2)
  const torch::Tensor joint2d = (p.unsqueeze(-1) * (anchors + regression)).sum(1);
  const torch::Tensor d = (p * depth).sum(1);  // (B, J)
  out.joints = torch::cat({joint2d, d.unsqueeze(-1)}, -1);
  out.classification = std::move(classification);
  out.regression = std::move(regression);
  out.depth = std::move(depth);
  return out;
}

A2JOutput A2JImpl::forward(const torch::Tensor& input) {
  ResNetFeatures f = Backbone->model->forward(input);
  const torch::Tensor x3 = F::dropout(f.x3, F::DropoutFuncOptions().p(dropout_).training(is_training()));
  const torch::Tensor x4 = F::dropout(f.x4, F::DropoutFuncOptions().p(dropout_).training(is_training()));
  return decode(flattenHead(classificationModel(x3), joints_, 1), flattenHead(regressionModel(x4), joints_, 2),
                flattenHead(DepthRegressionModel(x4), joints_, 1));
}

}  // namespace hv::nn
