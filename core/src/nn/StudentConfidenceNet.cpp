// The student of method.md §6.1: resnet -> avgpool -> fc 512->1000 -> dropout -> 1000->25, no ReLU between.
#include "nn/StudentConfidenceNet.h"

#include <torch/nn/functional/dropout.h>

namespace hv::nn {

StudentConfidenceNetImpl::StudentConfidenceNetImpl(std::int64_t views, double dropout) : dropout_(dropout) {
  resnet = register_module("resnet", ResNet(BackboneKind::ResNet18));
  fc = register_module("fc", torch::nn::Linear(1000, views));
}

torch::Tensor StudentConfidenceNetImpl::forward(const torch::Tensor& rawCropMm) {
  namespace F = torch::nn::functional;
  const torch::Tensor features = resnet->classify(resnet->forward(rawCropMm).x4);
  return fc(F::dropout(features, F::DropoutFuncOptions().p(dropout_).training(is_training())));
}

}  // namespace hv::nn
