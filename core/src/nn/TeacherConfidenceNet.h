// The teacher view-confidence network (A2JConfNet): encoder over A2J's head outputs, attention across views.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>

namespace hv::nn {

// One-head self-attention across views: Q, K, V = v W (256 -> 64, no bias), softmax(QK^T / 8),
// out = LN(v + fc(attn V)), LN eps 1e-6.
class ViewAttentionImpl : public torch::nn::Module {
 public:
  explicit ViewAttentionImpl(double dropout);
  torch::Tensor forward(const torch::Tensor& v);  // (B, N, 256)
  void setDropout(double p) { dropout_ = p; }

 private:
  double dropout_;
  torch::nn::Linear w_qs{nullptr}, w_ks{nullptr}, w_vs{nullptr}, fc{nullptr};
  torch::nn::LayerNorm layer_norm{nullptr};
};
TORCH_MODULE(ViewAttention);

// x = LN(x + W2 ReLU(W1 x)), both 256 -> 256 with bias, LN eps 1e-6.
class PositionwiseFeedForwardImpl : public torch::nn::Module {
 public:
  explicit PositionwiseFeedForwardImpl(double dropout);
  torch::Tensor forward(const torch::Tensor& x);
  void setDropout(double p) { dropout_ = p; }

 private:
  double dropout_;
  torch::nn::Linear w_1{nullptr}, w_2{nullptr};
  torch::nn::LayerNorm layer_norm{nullptr};
};
TORCH_MODULE(PositionwiseFeedForward);

struct TeacherOutput {
  torch::Tensor logits;        // (B, N) raw confidences
  torch::Tensor encodeOut;     // (B, N, J, 256)
  torch::Tensor viewFeatures;  // (B, N, 256), mean over joints
  torch::Tensor attentionOut;  // (B, N, 256)
  torch::Tensor ffnOut;        // (B, N, 256)
};

class TeacherConfidenceNetImpl : public torch::nn::Module {
 public:
  explicit TeacherConfidenceNetImpl(double dropout = 0.0);
  // Head outputs of N views: classification (B, N, 1936, J), regression (B, N, 1936, J, 2), depth (B, N, 1936, J).
  TeacherOutput forward(const torch::Tensor& classification, const torch::Tensor& regression,
                        const torch::Tensor& depth);
  // The same from encoderInput's maps of B*N views (in any memory format).
  TeacherOutput forwardMaps(const torch::Tensor& maps, std::int64_t b, std::int64_t n);
  // Every dropout inside the attention and the feed-forward block (0.5 while training, method.md §5.2).
  void setDropout(double p) {
    attention->setDropout(p);
    pos_ffn->setDropout(p);
  }
  // The (B*N*J, 64, 11, 11) encoder input: channel 4a+t (t: cls, offset 0, offset 1, depth) of anchor a,
  // spatially transposed: map[c][p][q] = head_t[anchor (p*11 + q)*16 + a].
  static torch::Tensor encoderInput(const torch::Tensor& classification, const torch::Tensor& regression,
                                    const torch::Tensor& depth);

 private:
  torch::nn::Sequential encode{nullptr};
  ViewAttention attention{nullptr};
  PositionwiseFeedForward pos_ffn{nullptr};
  torch::nn::Linear confidence_net{nullptr};
};
TORCH_MODULE(TeacherConfidenceNet);

}  // namespace hv::nn
