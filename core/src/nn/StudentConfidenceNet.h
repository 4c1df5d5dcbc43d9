// The light student (ConfNet): a dilated ResNet-18 on the raw crop in mm, predicting the 25 view logits.
#pragma once

#include "nn/ResNet.h"

namespace hv::nn {

class StudentConfidenceNetImpl : public torch::nn::Module {
 public:
  explicit StudentConfidenceNetImpl(std::int64_t views = 25, double dropout = 0.5);
  // rawCropMm: (B, 3, 176, 176) raw depth in mm, background 0 (NOT normalised, method.md §6.2).
  torch::Tensor forward(const torch::Tensor& rawCropMm);
  // The same from crops (B, 176, 176) in mm.
  torch::Tensor forwardCrops(const torch::Tensor& cropsMm) { return forward(inputFromCrops(cropsMm)); }
  // The network's input from crops (B, 176, 176) in mm: three identical channels.
  static torch::Tensor inputFromCrops(const torch::Tensor& cropsMm) {
    return cropsMm.unsqueeze(1).expand({-1, 3, -1, -1}).contiguous();
  }
  void setDropout(double p) { dropout_ = p; }  // before the last fc, while training (0.5 officially)
  const ResNetImpl& backbone() const { return *resnet; }
  const torch::nn::Linear& head() const { return fc; }  // the last fc, 1000 -> views

 private:
  double dropout_;
  ResNet resnet{nullptr};
  torch::nn::Linear fc{nullptr};
};
TORCH_MODULE(StudentConfidenceNet);

}  // namespace hv::nn
