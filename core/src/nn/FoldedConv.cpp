#include "nn/FoldedConv.h"

#include <ATen/ATen.h>

#include <cstdio>
#include <exception>
#include <string>

namespace hv::nn {

namespace {
template <typename A>
std::vector<std::int64_t> vectorOf(const A& expanding) {
  return std::vector<std::int64_t>(expanding->begin(), expanding->end());
}
}  // namespace

FoldedConv::FoldedConv(const torch::nn::Conv2d& conv, const torch::nn::BatchNorm2d& bn, c10::ScalarType dtype,
                       c10::MemoryFormat format) {
  torch::NoGradGuard noGrad;
  const auto& o = conv->options;
  stride_ = vectorOf(o.stride());
  using std::get;  // and, by argument-dependent lookup, c10::get where LibTorch's variant is c10's (1.13)
  padding_ = vectorOf(get<torch::ExpandingArray<2>>(o.padding()));
  dilation_ = vectorOf(o.dilation());
  torch::Tensor w = conv->weight.to(torch::kFloat).contiguous();
  torch::Tensor b = conv->bias.defined() ? conv->bias.to(torch::kFloat)
                                         : torch::zeros({w.size(0)}, w.options());
  if (bn) {
    const torch::Tensor scale = bn->weight.to(torch::kFloat) /
                                torch::sqrt(bn->running_var.to(torch::kFloat) + bn->options.eps());
    w = w * scale.view({-1, 1, 1, 1});
    b = (b - bn->running_mean.to(torch::kFloat)) * scale + bn->bias.to(torch::kFloat);
  }
  weight_ = w.to(dtype).contiguous(format);
  bias_ = b.to(dtype).contiguous();
}

bool FoldedConv::fusedOn(const torch::Tensor& x) const { return x.is_cuda() && fused_->load(); }

void FoldedConv::refuseFusion(const char* what) const {
  if (fused_->exchange(false)) {
    std::fprintf(stderr, "handview: cuDNN has no fused kernel for a %lldx%lld convolution of %lld channels; it runs unfused: %s\n",
                 static_cast<long long>(weight_.size(2)), static_cast<long long>(weight_.size(3)),
                 static_cast<long long>(weight_.size(1)), std::string(what).substr(0, 200).c_str());
  }
}

torch::Tensor FoldedConv::operator()(const torch::Tensor& x) const {
  return at::conv2d(x.to(weight_.scalar_type()), weight_, bias_, stride_, padding_, dilation_);
}

torch::Tensor FoldedConv::relu(const torch::Tensor& x) const {
  const torch::Tensor in = x.to(weight_.scalar_type());
  if (fusedOn(in)) {
    try {
      return at::cudnn_convolution_relu(in, weight_, bias_, stride_, padding_, dilation_, 1);
    } catch (const std::exception& e) {
      refuseFusion(e.what());
    }
  }
  return at::conv2d(in, weight_, bias_, stride_, padding_, dilation_).relu_();
}

torch::Tensor FoldedConv::addRelu(const torch::Tensor& x, const torch::Tensor& residual) const {
  const torch::Tensor in = x.to(weight_.scalar_type());
  const torch::Tensor z = residual.to(weight_.scalar_type());
  if (fusedOn(in)) {
    try {
      return at::cudnn_convolution_add_relu(in, weight_, z, 1.0, bias_, stride_, padding_, dilation_, 1);
    } catch (const std::exception& e) {
      refuseFusion(e.what());
    }
  }
  return at::conv2d(in, weight_, bias_, stride_, padding_, dilation_).add_(z).relu_();
}

}  // namespace hv::nn
