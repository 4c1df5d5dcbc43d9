// The modified ResNets of the method: layer4 with stride 1 and dilation 2, torchvision parameter names.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/batchnorm.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>
#include <string>

namespace hv::nn {

// ResNet18Tiny ("resnet18-tiny": one BasicBlock per layer at 1/8 width, A2J heads 32 wide) exists only so
// that tests and CPU smoke runs can train in seconds; it reproduces nothing official.
enum class BackboneKind { ResNet18, ResNet34, ResNet50, ResNet18Tiny };
BackboneKind backboneFromName(const std::string& name);  // "resnet18", "resnet34", "resnet50", "resnet18-tiny"
std::string backboneName(BackboneKind kind);

// A BasicBlock (two 3x3 convs) or a Bottleneck (1x1, 3x3, 1x1; stride in the 3x3) with torchvision's names.
class ResNetBlockImpl : public torch::nn::Module {
 public:
  ResNetBlockImpl(bool bottleneck, std::int64_t inPlanes, std::int64_t planes, std::int64_t stride,
                  std::int64_t dilation);
  torch::Tensor forward(torch::Tensor x);

 private:
  friend class FoldedResNet;
  bool bottleneck_;
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
  torch::nn::Sequential downsample{nullptr};
};
TORCH_MODULE(ResNetBlock);

struct ResNetFeatures {
  torch::Tensor x3, x4;  // layer3 (stride 16) and layer4 (still stride 16: dilated) outputs
};

class ResNetImpl : public torch::nn::Module {
 public:
  explicit ResNetImpl(BackboneKind kind);
  ResNetFeatures forward(torch::Tensor x);
  // Global average pool of layer4 and the 1000-way fc (the student uses it; A2J keeps it unused).
  torch::Tensor classify(const torch::Tensor& x4);
  std::int64_t x3Channels() const { return x3Channels_; }
  std::int64_t x4Channels() const { return x4Channels_; }

 private:
  torch::nn::Sequential makeLayer(bool bottleneck, std::int64_t& inPlanes, std::int64_t planes, int blocks,
                                  std::int64_t stride, bool dilateLaterBlocks);
  friend class FoldedResNet;
  torch::nn::Conv2d conv1{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr};
  torch::nn::Sequential layer1{nullptr}, layer2{nullptr}, layer3{nullptr}, layer4{nullptr};
  torch::nn::Linear fc{nullptr};
  std::int64_t x3Channels_ = 0, x4Channels_ = 0;
};
TORCH_MODULE(ResNet);

}  // namespace hv::nn
