// Internal to hv_core: one convolution with the batch norm after it folded in, for inference on CUDA.
#pragma once

#include <torch/nn/modules/batchnorm.h>
#include <torch/nn/modules/conv.h>

#include <atomic>
#include <memory>
#include <vector>

namespace hv::nn {

// W' = W * s and b' = (b - mean) * s + beta with s = gamma / sqrt(var + eps): the same affine map as
// conv -> BN in eval mode, as one convolution with a bias. On CUDA, relu() and addRelu() run as one cuDNN
// kernel each (convolution, bias, residual, ReLU, in fp32 inside the kernel), where the modules take three
// or four: at batch 1 the network is a chain of small kernels, each costing its launch and its tail, and
// batched, the separate BN and ReLU passes re-read every activation. The folded weights are copies: the
// modules and their checkpoint keys stay as they are.
class FoldedConv {
 public:
  // bn may be empty (A2J's output convolutions). The weights are folded in fp32, then stored in `dtype`
  // and `format` on the convolution's device; the bias stays in fp32 where cuDNN takes it so.
  FoldedConv(const torch::nn::Conv2d& conv, const torch::nn::BatchNorm2d& bn, c10::ScalarType dtype,
             c10::MemoryFormat format);

  torch::Tensor operator()(const torch::Tensor& x) const;                              // conv + bias
  torch::Tensor relu(const torch::Tensor& x) const;                                    // relu(conv + bias)
  torch::Tensor addRelu(const torch::Tensor& x, const torch::Tensor& residual) const;  // relu(conv + bias + residual)

 private:
  // How this convolution runs on CUDA, best first. A fused kernel with the bias in fp32 keeps the folded
  // bias exact: b' is a difference of terms larger than itself, and bf16 would round it to 3 digits.
  enum Mode : int { kFusedFloatBias, kFusedHalfBias, kUnfused };
  torch::Tensor fused(const torch::Tensor& in, const torch::Tensor* residual) const;
  torch::Tensor weight_, bias_, halfBias_;  // bias_ in fp32, halfBias_ in the weights' dtype
  std::vector<std::int64_t> stride_, padding_, dilation_;
  // cuDNN may lack a kernel for a mode (the 3-channel stem, say): the convolution then steps down, once.
  // Shared so that copies agree; atomic because batches may run on several threads.
  std::shared_ptr<std::atomic<int>> mode_ = std::make_shared<std::atomic<int>>(kFusedFloatBias);
};

}  // namespace hv::nn
