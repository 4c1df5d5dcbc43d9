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
  // and `format` on the convolution's device.
  FoldedConv(const torch::nn::Conv2d& conv, const torch::nn::BatchNorm2d& bn, c10::ScalarType dtype,
             c10::MemoryFormat format);

  // Adds this convolution's bias to `into`'s and drops its own. For a residual block's downsample, whose
  // output only ever meets the block's last convolution's: relu(conv(x) + b + down(x0) + b_d) needs the two
  // biases once, and without one the downsample is a bare cuDNN convolution. Its separate bias pass over a
  // large output was 6 % of a 25-view frame's GPU time in Nsight Compute.
  void moveBiasInto(FoldedConv& into);

  torch::Tensor operator()(const torch::Tensor& x) const;                              // conv + bias
  torch::Tensor relu(const torch::Tensor& x) const;                                    // relu(conv + bias)
  torch::Tensor addRelu(const torch::Tensor& x, const torch::Tensor& residual) const;  // relu(conv + bias + residual)

 private:
  torch::Tensor fused(const torch::Tensor& in, const torch::Tensor* residual) const;
  // The fused kernels take the bias in the weights' dtype (cuDNN 9 found no engine for an fp32 bias with
  // bf16 data on an H200), which rounds b', a difference of larger terms: in bf16 that moved the trained
  // model's fused joints by 0.07 mm, in fp16 by 0.007 mm. The unfused bias add stays in fp32. bias_ is
  // undefined once moved.
  torch::Tensor weight_, bias_, halfBias_;
  std::vector<std::int64_t> stride_, padding_, dilation_;
  // cuDNN may lack a fused kernel for a shape: the convolution then runs unfused from there on. Shared so
  // that copies agree; atomic because batches may run on several threads.
  std::shared_ptr<std::atomic<bool>> fusedKernel_ = std::make_shared<std::atomic<bool>>(true);
};

}  // namespace hv::nn
