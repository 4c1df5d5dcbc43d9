// A2J (anchor-to-joint) as the official implementation builds it: backbone, three heads, 1936 anchors.
#pragma once

#include "nn/ResNet.h"

#include <torch/nn/module.h>

namespace hv::nn {

constexpr int kFeatureSize = 11;  // 176 / 16
constexpr int kAnchorsPerCell = 16;
constexpr int kAnchorCount = kFeatureSize * kFeatureSize * kAnchorsPerCell;  // 1936

// One head: 4 x [conv3x3 (256) -> BN -> ReLU] then an output conv3x3, all convs with bias.
class A2JHeadImpl : public torch::nn::Module {
 public:
  A2JHeadImpl(std::int64_t inChannels, std::int64_t outChannels, std::int64_t width = 256);
  torch::Tensor forward(torch::Tensor x);
  // Also returns the activations after the first and the last conv-BN-ReLU block (for parity tests).
  torch::Tensor forwardWithActivations(torch::Tensor x, torch::Tensor* act1, torch::Tensor* act4);

 private:
  friend class FoldedA2J;
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr}, conv4{nullptr}, output{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr}, bn4{nullptr};
};
TORCH_MODULE(A2JHead);

// Holds the ResNet under the name "model", as the official Backbone wrapper does.
class A2JBackboneImpl : public torch::nn::Module {
 public:
  explicit A2JBackboneImpl(BackboneKind kind) { model = register_module("model", ResNet(kind)); }
  ResNet model{nullptr};
};
TORCH_MODULE(A2JBackbone);

struct A2JOutput {
  torch::Tensor classification;  // (B, 1936, J) anchor logits, official flattened layout
  torch::Tensor regression;      // (B, 1936, J, 2) in-plane offsets
  torch::Tensor depth;           // (B, 1936, J) normalised depth per anchor
  torch::Tensor anchorJoints;    // (B, J, 2) softmax-weighted anchors
  torch::Tensor joints;          // (B, J, 3): crop u, crop v (see the transposed-anchor quirk), normalised depth
};

class A2JImpl : public torch::nn::Module {
 public:
  A2JImpl(std::int64_t joints, BackboneKind backbone, double dropout = 0.0);
  // input: (B, 3, 176, 176) normalised crops (method.md §1.4).
  A2JOutput forward(const torch::Tensor& input);
  // Flattens raw head maps (B, A*J*components, 11, 11) into (B, 1936, J[, components]) exactly as the official
  // heads do: permute to (B, W, H, C), then view. Anchor n = (w*11 + h)*16 + a.
  static torch::Tensor flattenHead(const torch::Tensor& raw, std::int64_t joints, std::int64_t components);
  // Softmax over the anchors and the anchor-weighted sums of §4.
  A2JOutput decode(torch::Tensor classification, torch::Tensor regression, torch::Tensor depth) const;
  // anchor[(w*11 + h)*16 + 4i + m] = (16h + P[i], 16w + P[m]), P = {2, 6, 10, 14}: the transposed layout.
  static torch::Tensor makeAnchors();

  std::int64_t jointCount() const { return joints_; }
  // The anchors move with the weights: a copy from the host in every forward pass would synchronise with
  // it and could not be captured in a CUDA graph.
  using torch::nn::Module::to;
  void to(torch::Device device, torch::Dtype dtype, bool nonBlocking = false) override;
  void to(torch::Device device, bool nonBlocking = false) override;
  // Dropout on x3 and x4 while training (0.5 for the teacher stage, method.md §4); inference ignores it.
  void setDropout(double p) { dropout_ = p; }
  A2JHead classificationHead() const { return classificationModel; }
  A2JHead regressionHead() const { return regressionModel; }
  A2JHead depthHead() const { return DepthRegressionModel; }
  const ResNetImpl& backbone() const { return *Backbone->model; }

 private:
  std::int64_t joints_;
  double dropout_;
  A2JBackbone Backbone{nullptr};
  A2JHead regressionModel{nullptr}, classificationModel{nullptr}, DepthRegressionModel{nullptr};
  torch::Tensor anchors_;  // not a parameter or buffer: the official checkpoints do not store it
};
TORCH_MODULE(A2J);

}  // namespace hv::nn
