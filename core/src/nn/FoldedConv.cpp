#include "nn/FoldedConv.h"

#include "hv/core/Log.h"

#include <ATen/ATen.h>
#include <c10/util/Exception.h>

#include <exception>
#include <string>

namespace hv::nn {

namespace {
template <typename A>
std::vector<std::int64_t> vectorOf(const A& expanding) {
  return std::vector<std::int64_t>(expanding->begin(), expanding->end());
}

// Once per process: which convolution first found no fused kernel, and why.
void reportUnfused(const torch::Tensor& weight, const char* why) {
  static std::atomic<bool> told{false};
  if (told.exchange(true)) return;
  Log::info(std::string("cuDNN has no fused kernel for a ") + c10::toString(weight.scalar_type()) + " " +
            std::to_string(weight.size(2)) + "x" + std::to_string(weight.size(3)) + " convolution of " +
            std::to_string(weight.size(1)) + " channels (" + std::string(why).substr(0, 160) + "); it runs unfused");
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
  torch::Tensor b = conv->bias.defined() ? conv->bias.to(torch::kFloat) : torch::zeros({w.size(0)}, w.options());
  if (bn) {
    const torch::Tensor scale =
        bn->weight.to(torch::kFloat) / torch::sqrt(bn->running_var.to(torch::kFloat) + bn->options.eps());
    w = w * scale.view({-1, 1, 1, 1});
    b = (b - bn->running_mean.to(torch::kFloat)) * scale + bn->bias.to(torch::kFloat);
  }
  weight_ = w.to(dtype).contiguous(format);
  bias_ = b.contiguous();
  halfBias_ = b.to(dtype).contiguous();
}

torch::Tensor FoldedConv::fused(const torch::Tensor& in, const torch::Tensor* residual) const {
  if (in.is_cuda() && fusedKernel_->load()) {
    try {
      return residual ? at::cudnn_convolution_add_relu(in, weight_, residual->to(weight_.scalar_type()), 1.0, halfBias_,
                                                       stride_, padding_, dilation_, 1)
                      : at::cudnn_convolution_relu(in, weight_, halfBias_, stride_, padding_, dilation_, 1);
    } catch (const c10::OutOfMemoryError&) {
      throw;  // not the kernel's lack: the unfused convolution would need as much
    } catch (const std::exception& e) {
      reportUnfused(weight_, e.what());
      fusedKernel_->store(false);
    }
  }
  torch::Tensor out = (*this)(in);
  if (residual) out.add_(*residual);
  return out.relu_();
}

void FoldedConv::moveBiasInto(FoldedConv& into) {
  into.bias_ = into.bias_ + bias_;
  into.halfBias_ = into.bias_.to(into.weight_.scalar_type());
  bias_ = torch::Tensor();
  halfBias_ = torch::zeros_like(halfBias_);
}

torch::Tensor FoldedConv::operator()(const torch::Tensor& x) const {
  torch::Tensor out = at::conv2d(x.to(weight_.scalar_type()), weight_, {}, stride_, padding_, dilation_);
  // The bias is added by a separate kernel either way (as LibTorch's own convolution does), so in fp32.
  return bias_.defined() ? out.add_(bias_.view({1, -1, 1, 1})) : out;
}

torch::Tensor FoldedConv::relu(const torch::Tensor& x) const { return fused(x.to(weight_.scalar_type()), nullptr); }

torch::Tensor FoldedConv::addRelu(const torch::Tensor& x, const torch::Tensor& residual) const {
  return fused(x.to(weight_.scalar_type()), &residual);
}

}  // namespace hv::nn
