// Internal to hv_core: A2J with its batch norms folded (FoldedResNet, FoldedConv), for CUDA batches.
#pragma once

#include "nn/A2J.h"
#include "nn/AnchorDecode.h"
#include "nn/FoldedResNet.h"

#include <optional>
#include <vector>

namespace hv::nn {

class FoldedA2J {
 public:
  // A snapshot of `a2j`'s weights in `dtype` and `format`; decoding in fp32 (decodeHeads). `a2j` must
  // outlive this.
  FoldedA2J(const A2JImpl& a2j, c10::ScalarType dtype, c10::MemoryFormat format);
  // A2JImpl::forward's joints in eval mode, and the teacher's input maps if asked for.
  DecodedHeads forward(const torch::Tensor& input, bool teacherMaps) const;

 private:
  struct Head {
    Head(const A2JHeadImpl& head, c10::ScalarType dtype, c10::MemoryFormat format);
    torch::Tensor forward(const torch::Tensor& x) const;
    std::vector<FoldedConv> blocks;    // conv-BN-ReLU x 4
    std::optional<FoldedConv> output;  // conv with bias
  };
  const A2JImpl& a2j_;
  FoldedResNet backbone_;
  Head classification_, regression_, depth_;
};

}  // namespace hv::nn
