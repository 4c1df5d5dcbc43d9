#include "nn/FoldedA2J.h"

namespace hv::nn {

FoldedA2J::Head::Head(const A2JHeadImpl& h, c10::ScalarType dtype, c10::MemoryFormat format) {
  blocks.emplace_back(h.conv1, h.bn1, dtype, format);
  blocks.emplace_back(h.conv2, h.bn2, dtype, format);
  blocks.emplace_back(h.conv3, h.bn3, dtype, format);
  blocks.emplace_back(h.conv4, h.bn4, dtype, format);
  output.emplace(h.output, torch::nn::BatchNorm2d(nullptr), dtype, format);
}

torch::Tensor FoldedA2J::Head::forward(const torch::Tensor& input) const {
  torch::Tensor x = input;
  for (const FoldedConv& block : blocks) x = block.relu(x);
  return (*output)(x);
}

FoldedA2J::FoldedA2J(const A2JImpl& a2j, c10::ScalarType dtype, c10::MemoryFormat format)
    : a2j_(a2j),
      backbone_(a2j.backbone(), dtype, format),
      classification_(*a2j.classificationHead(), dtype, format),
      regression_(*a2j.regressionHead(), dtype, format),
      depth_(*a2j.depthHead(), dtype, format) {}

DecodedHeads FoldedA2J::forward(const torch::Tensor& input, bool teacherMaps) const {
  const ResNetFeatures f = backbone_.forward(input);
  return decodeHeads(a2j_, classification_.forward(f.x3), regression_.forward(f.x4), depth_.forward(f.x4), teacherMaps);
}

}  // namespace hv::nn
