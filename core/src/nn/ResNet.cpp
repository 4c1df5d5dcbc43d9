// ResNet-18/34/50 with the method's dilated layer4 (method.md §4, §6.1).
#include "nn/ResNet.h"

#include "hv/core/Error.h"

#include <torch/nn/functional/activation.h>
#include <torch/nn/functional/pooling.h>

namespace hv::nn {

namespace F = torch::nn::functional;

BackboneKind backboneFromName(const std::string& name) {
  if (name == "resnet18") return BackboneKind::ResNet18;
  if (name == "resnet34") return BackboneKind::ResNet34;
  if (name == "resnet50") return BackboneKind::ResNet50;
  if (name == "resnet18-tiny") return BackboneKind::ResNet18Tiny;
  throw Error("unknown backbone '" + name + "' (known: resnet18, resnet34, resnet50, resnet18-tiny)");
}

std::string backboneName(BackboneKind kind) {
  switch (kind) {
    case BackboneKind::ResNet18:
      return "resnet18";
    case BackboneKind::ResNet34:
      return "resnet34";
    case BackboneKind::ResNet50:
      return "resnet50";
    case BackboneKind::ResNet18Tiny:
      return "resnet18-tiny";
  }
  return "resnet50";
}

namespace {
torch::nn::Conv2d conv(std::int64_t in, std::int64_t out, std::int64_t k, std::int64_t stride = 1,
                       std::int64_t padding = 0, std::int64_t dilation = 1) {
  return torch::nn::Conv2d(
      torch::nn::Conv2dOptions(in, out, k).stride(stride).padding(padding).dilation(dilation).bias(false));
}
}  // namespace

ResNetBlockImpl::ResNetBlockImpl(bool bottleneck, std::int64_t inPlanes, std::int64_t planes, std::int64_t stride,
                                 std::int64_t dilation)
    : bottleneck_(bottleneck) {
  const std::int64_t outPlanes = bottleneck ? planes * 4 : planes;
  if (bottleneck) {
    conv1 = register_module("conv1", conv(inPlanes, planes, 1));
    bn1 = register_module("bn1", torch::nn::BatchNorm2d(planes));
    conv2 = register_module("conv2", conv(planes, planes, 3, stride, dilation, dilation));
    bn2 = register_module("bn2", torch::nn::BatchNorm2d(planes));
    conv3 = register_module("conv3", conv(planes, outPlanes, 1));
    bn3 = register_module("bn3", torch::nn::BatchNorm2d(outPlanes));
  } else {
    conv1 = register_module("conv1", conv(inPlanes, planes, 3, stride, 1));
    bn1 = register_module("bn1", torch::nn::BatchNorm2d(planes));
    conv2 = register_module("conv2", conv(planes, planes, 3, 1, dilation, dilation));
    bn2 = register_module("bn2", torch::nn::BatchNorm2d(planes));
  }
  if (stride != 1 || inPlanes != outPlanes) {
    downsample = register_module(
        "downsample", torch::nn::Sequential(conv(inPlanes, outPlanes, 1, stride), torch::nn::BatchNorm2d(outPlanes)));
  }
}

torch::Tensor ResNetBlockImpl::forward(torch::Tensor x) {
  torch::Tensor identity = downsample ? downsample->forward(x) : x;
  torch::Tensor out = F::relu(bn1(conv1(x)));
  if (bottleneck_) {
    out = F::relu(bn2(conv2(out)));
    out = bn3(conv3(out));
  } else {
    out = bn2(conv2(out));
  }
  return F::relu(out + identity);
}

ResNetImpl::ResNetImpl(BackboneKind kind) {
  const bool bottleneck = kind == BackboneKind::ResNet50;
  const bool tiny = kind == BackboneKind::ResNet18Tiny;
  const std::array<int, 4> blocks = tiny                             ? std::array<int, 4>{1, 1, 1, 1}
                                    : kind == BackboneKind::ResNet18 ? std::array<int, 4>{2, 2, 2, 2}
                                                                     : std::array<int, 4>{3, 4, 6, 3};
  const std::int64_t w = tiny ? 8 : 64;
  conv1 = register_module("conv1", conv(3, w, 7, 2, 3));
  bn1 = register_module("bn1", torch::nn::BatchNorm2d(w));
  std::int64_t inPlanes = w;
  layer1 = register_module("layer1", makeLayer(bottleneck, inPlanes, w, blocks[0], 1, false));
  layer2 = register_module("layer2", makeLayer(bottleneck, inPlanes, 2 * w, blocks[1], 2, false));
  layer3 = register_module("layer3", makeLayer(bottleneck, inPlanes, 4 * w, blocks[2], 2, false));
  x3Channels_ = inPlanes;
  // Stride 1 keeps layer4 at 11x11 for the 176x176 crop; its later blocks dilate their 3x3 conv by 2.
  layer4 = register_module("layer4", makeLayer(bottleneck, inPlanes, 8 * w, blocks[3], 1, true));
  x4Channels_ = inPlanes;
  fc = register_module("fc", torch::nn::Linear(inPlanes, 1000));
}

torch::nn::Sequential ResNetImpl::makeLayer(bool bottleneck, std::int64_t& inPlanes, std::int64_t planes, int blocks,
                                            std::int64_t stride, bool dilateLaterBlocks) {
  torch::nn::Sequential layer;
  for (int b = 0; b < blocks; ++b) {
    layer->push_back(
        ResNetBlock(bottleneck, inPlanes, planes, b == 0 ? stride : 1, dilateLaterBlocks && b > 0 ? 2 : 1));
    inPlanes = bottleneck ? planes * 4 : planes;
  }
  return layer;
}

ResNetFeatures ResNetImpl::forward(torch::Tensor x) {
  x = F::relu(bn1(conv1(x)));
  x = F::max_pool2d(x, F::MaxPool2dFuncOptions(3).stride(2).padding(1));
  x = layer2->forward(layer1->forward(x));
  ResNetFeatures features;
  features.x3 = layer3->forward(x);
  features.x4 = layer4->forward(features.x3);
  return features;
}

torch::Tensor ResNetImpl::classify(const torch::Tensor& x4) {
  return fc(F::adaptive_avg_pool2d(x4, F::AdaptiveAvgPool2dFuncOptions(1)).flatten(1));
}

}  // namespace hv::nn
