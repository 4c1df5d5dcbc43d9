// The tensor twin of the host fusion; tests/core/TensorFusionTest.cpp holds it to the host version.
#include "TensorFusion.h"

#include <torch/torch.h>

namespace hv::batch {

torch::Tensor fusionWeights(Fusion fusion, const torch::Tensor& selectedLogits, const torch::Tensor& selectedXyz) {
  if (fusion == Fusion::Mean) {
    const std::int64_t n = selectedXyz.size(1);
    return torch::full({selectedXyz.size(0), n}, 1.0 / static_cast<double>(n), selectedXyz.options());
  }
  return torch::softmax(selectedLogits, 1);
}

torch::Tensor fuseJoints(const torch::Tensor& xyz, const torch::Tensor& weights) {
  return (weights.view({xyz.size(0), xyz.size(1), 1, 1}) * xyz).sum(1);
}

torch::Tensor fuseTopK(const torch::Tensor& logits, const torch::Tensor& xyz, int k) {
  const auto [values, index] = logits.topk(k, 1);
  const std::int64_t b = xyz.size(0), j = xyz.size(2);
  const torch::Tensor chosen = xyz.gather(1, index.view({b, k, 1, 1}).expand({b, k, j, 3}));
  return fuseJoints(chosen, fusionWeights(Fusion::Confidence, values, chosen));
}

}  // namespace hv::batch
