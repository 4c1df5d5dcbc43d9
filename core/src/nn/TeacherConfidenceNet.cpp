// The teacher confidence network (method.md §5.1, §5.2).
#include "nn/TeacherConfidenceNet.h"

#include "nn/A2J.h"

#include <torch/nn/functional/activation.h>
#include <torch/nn/functional/dropout.h>
#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/batchnorm.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/pooling.h>

namespace hv::nn {

namespace F = torch::nn::functional;

namespace {
torch::nn::LayerNorm layerNorm() { return torch::nn::LayerNorm(torch::nn::LayerNormOptions({256}).eps(1e-6)); }
torch::Tensor drop(const torch::Tensor& x, double p, bool training) {
  return F::dropout(x, F::DropoutFuncOptions().p(p).training(training));
}
}  // namespace

ViewAttentionImpl::ViewAttentionImpl(double dropout) : dropout_(dropout) {
  w_qs = register_module("w_qs", torch::nn::Linear(torch::nn::LinearOptions(256, 64).bias(false)));
  w_ks = register_module("w_ks", torch::nn::Linear(torch::nn::LinearOptions(256, 64).bias(false)));
  w_vs = register_module("w_vs", torch::nn::Linear(torch::nn::LinearOptions(256, 64).bias(false)));
  fc = register_module("fc", torch::nn::Linear(torch::nn::LinearOptions(64, 256).bias(false)));
  layer_norm = register_module("layer_norm", layerNorm());
}

torch::Tensor ViewAttentionImpl::forward(const torch::Tensor& v) {
  const torch::Tensor q = w_qs(v), k = w_ks(v), values = w_vs(v);
  torch::Tensor attn = torch::softmax(torch::matmul(q / 8.0, k.transpose(1, 2)), -1);  // temperature sqrt(64)
  attn = drop(attn, dropout_, is_training());
  const torch::Tensor out = drop(fc(torch::matmul(attn, values)), dropout_, is_training());
  return layer_norm(out + v);
}

PositionwiseFeedForwardImpl::PositionwiseFeedForwardImpl(double dropout) : dropout_(dropout) {
  w_1 = register_module("w_1", torch::nn::Linear(256, 256));
  w_2 = register_module("w_2", torch::nn::Linear(256, 256));
  layer_norm = register_module("layer_norm", layerNorm());
}

torch::Tensor PositionwiseFeedForwardImpl::forward(const torch::Tensor& x) {
  return layer_norm(x + drop(w_2(F::relu(w_1(x))), dropout_, is_training()));
}

TeacherConfidenceNetImpl::TeacherConfidenceNetImpl(double dropout) {
  using namespace torch::nn;
  auto conv = [](std::int64_t in, std::int64_t out, std::int64_t k, std::int64_t pad) {
    return Conv2d(Conv2dOptions(in, out, k).padding(pad).bias(true));
  };
  // Indices 0..8 are the official state-dict indices: conv, BN, ReLU, pool, conv, BN, ReLU, pool, conv.
  encode = register_module(
      "encode", Sequential(conv(64, 64, 3, 1), BatchNorm2d(64), ReLU(), MaxPool2d(MaxPool2dOptions(3).stride(2)),
                           conv(64, 128, 3, 1), BatchNorm2d(128), ReLU(), MaxPool2d(MaxPool2dOptions(3).stride(2)),
                           conv(128, 256, 2, 0)));
  attention = register_module("attention", ViewAttention(dropout));
  pos_ffn = register_module("pos_ffn", PositionwiseFeedForward(dropout));
  confidence_net = register_module("confidence_net", Linear(256, 1));
}

torch::Tensor TeacherConfidenceNetImpl::encoderInput(const torch::Tensor& classification,
                                                     const torch::Tensor& regression, const torch::Tensor& depth) {
  const std::int64_t b = classification.size(0), n = classification.size(1), j = classification.size(3);
  // (B, N, 1936, J, 4) with t = cls, offset 0, offset 1, depth; the 1936 anchors split as (w, h, a).
  const torch::Tensor stacked =
      torch::stack({classification, regression.select(-1, 0), regression.select(-1, 1), depth}, -1)
          .view({b, n, kFeatureSize, kFeatureSize, kAnchorsPerCell, j, 4});
  // -> (B, N, J, a, t, w, h): channel 4a+t, map[p = w][q = h].
  return stacked.permute({0, 1, 5, 4, 6, 2, 3}).reshape({b * n * j, 4 * kAnchorsPerCell, kFeatureSize, kFeatureSize});
}

TeacherOutput TeacherConfidenceNetImpl::forward(const torch::Tensor& classification, const torch::Tensor& regression,
                                                const torch::Tensor& depth) {
  return forwardMaps(encoderInput(classification, regression, depth), classification.size(0), classification.size(1));
}

TeacherOutput TeacherConfidenceNetImpl::forwardMaps(const torch::Tensor& maps, std::int64_t b, std::int64_t n) {
  TeacherOutput out;
  out.encodeOut = encode->forward(maps).reshape({b, n, -1, 256});
  out.viewFeatures = out.encodeOut.mean(2);
  out.attentionOut = attention(out.viewFeatures);
  out.ffnOut = pos_ffn(out.attentionOut);
  out.logits = confidence_net(out.ffnOut).squeeze(-1);
  return out;
}

}  // namespace hv::nn
