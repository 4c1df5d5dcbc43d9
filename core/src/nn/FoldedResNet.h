// Internal to hv_core: a ResNet of ResNet.h with every batch norm folded into its convolution (FoldedConv).
#pragma once

#include "nn/FoldedConv.h"
#include "nn/ResNet.h"

#include <array>
#include <optional>

namespace hv::nn {

class FoldedResNet {
 public:
  // A snapshot of `net`'s weights in `dtype` and `format`; later changes to `net` are not seen.
  FoldedResNet(const ResNetImpl& net, c10::ScalarType dtype, c10::MemoryFormat format);
  ResNetFeatures forward(const torch::Tensor& x) const;   // as ResNetImpl::forward, in `dtype`
  torch::Tensor classify(const torch::Tensor& x4) const;  // as ResNetImpl::classify, in fp32

 private:
  struct Block {
    std::optional<FoldedConv> conv1, conv2, conv3, downsample;  // conv3 only in a bottleneck
    torch::Tensor forward(const torch::Tensor& x) const;
  };
  std::optional<FoldedConv> stem_;
  std::array<std::vector<Block>, 4> layers_;
  torch::Tensor fcWeight_, fcBias_;
};

}  // namespace hv::nn
