#include "nn/FoldedResNet.h"

#include "nn/StemMaxPool.h"

#include <torch/nn/functional/pooling.h>

namespace hv::nn {

namespace F = torch::nn::functional;

FoldedResNet::FoldedResNet(const ResNetImpl& net, c10::ScalarType dtype, c10::MemoryFormat format) {
  stem_.emplace(net.conv1, net.bn1, dtype, format);
  const std::array<const torch::nn::Sequential*, 4> layers = {&net.layer1, &net.layer2, &net.layer3, &net.layer4};
  for (size_t l = 0; l < layers.size(); ++l) {
    for (size_t b = 0; b < (*layers[l])->size(); ++b) {
      const auto& block = *std::dynamic_pointer_cast<ResNetBlockImpl>((*layers[l])->ptr(b));
      Block folded;
      folded.conv1.emplace(block.conv1, block.bn1, dtype, format);
      folded.conv2.emplace(block.conv2, block.bn2, dtype, format);
      if (block.bottleneck_) folded.conv3.emplace(block.conv3, block.bn3, dtype, format);
      if (block.downsample) {
        folded.downsample.emplace(std::dynamic_pointer_cast<torch::nn::Conv2dImpl>(block.downsample->ptr(0)),
                                  std::dynamic_pointer_cast<torch::nn::BatchNorm2dImpl>(block.downsample->ptr(1)),
                                  dtype, format);
        folded.downsample->moveBiasInto(folded.conv3 ? *folded.conv3 : *folded.conv2);
      }
      layers_[l].push_back(std::move(folded));
    }
  }
  fcWeight_ = net.fc->weight.detach().to(torch::kFloat);
  fcBias_ = net.fc->bias.detach().to(torch::kFloat);
}

torch::Tensor FoldedResNet::Block::forward(const torch::Tensor& x) const {
  const torch::Tensor identity = downsample ? (*downsample)(x) : x;
  const torch::Tensor out = conv1->relu(x);
  return conv3 ? conv3->addRelu(conv2->relu(out), identity) : conv2->addRelu(out, identity);
}

ResNetFeatures FoldedResNet::forward(const torch::Tensor& input) const {
  torch::Tensor x = stemMaxPool(stem_->relu(input));
  for (size_t l = 0; l < 3; ++l) {
    for (const Block& block : layers_[l]) x = block.forward(x);
  }
  ResNetFeatures features;
  features.x3 = x;
  for (const Block& block : layers_[3]) x = block.forward(x);
  features.x4 = x;
  return features;
}

torch::Tensor FoldedResNet::classify(const torch::Tensor& x4) const {
  const torch::Tensor pooled = F::adaptive_avg_pool2d(x4, F::AdaptiveAvgPool2dFuncOptions(1)).flatten(1);
  return torch::linear(pooled.to(torch::kFloat), fcWeight_, fcBias_);
}

}  // namespace hv::nn
