// torch.optim.Adam's update (amsgrad off): L2 decay added to the gradient, bias-corrected moments.
#include "nn/Adam.h"

#include "hv/core/Error.h"

#include <cmath>
#include <map>
#include <torch/torch.h>

namespace hv::nn {

Adam::Adam(std::vector<std::pair<std::string, torch::Tensor>> parameters, double learningRate, double weightDecay,
           double beta1, double beta2, double eps)
    : lr_(learningRate), weightDecay_(weightDecay), beta1_(beta1), beta2_(beta2), eps_(eps) {
  for (auto& [name, p] : parameters) {
    slots_.push_back({name, p, torch::zeros_like(p, torch::MemoryFormat::Preserve),
                      torch::zeros_like(p, torch::MemoryFormat::Preserve)});
  }
}

void Adam::zeroGrad() {
  for (Slot& s : slots_) {
    if (s.param.grad().defined()) s.param.mutable_grad() = torch::Tensor();
  }
}

void Adam::step() {
  torch::NoGradGuard noGrad;
  ++steps_;
  const double correction1 = 1 - std::pow(beta1_, static_cast<double>(steps_));
  const double correction2 = 1 - std::pow(beta2_, static_cast<double>(steps_));
  for (Slot& s : slots_) {
    if (!s.param.grad().defined()) continue;
    torch::Tensor g = s.param.grad();
    if (weightDecay_ != 0) g = g.add(s.param, weightDecay_);
    s.m.mul_(beta1_).add_(g, 1 - beta1_);
    s.v.mul_(beta2_).addcmul_(g, g, 1 - beta2_);
    const torch::Tensor denom = (s.v.sqrt() / std::sqrt(correction2)).add_(eps_);
    s.param.addcdiv_(s.m, denom, -lr_ / correction1);
  }
}

std::vector<std::pair<std::string, torch::Tensor>> Adam::state() const {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const Slot& s : slots_) {
    out.emplace_back("adam.m." + s.name, s.m.to(torch::kCPU));
    out.emplace_back("adam.v." + s.name, s.v.to(torch::kCPU));
  }
  return out;
}

void Adam::loadState(const std::vector<std::pair<std::string, torch::Tensor>>& tensors, std::int64_t steps,
                     const std::string& what) {
  const std::map<std::string, torch::Tensor> byName(tensors.begin(), tensors.end());
  torch::NoGradGuard noGrad;
  for (Slot& s : slots_) {
    for (auto [key, target] : {std::pair{"adam.m." + s.name, &s.m}, std::pair{"adam.v." + s.name, &s.v}}) {
      const auto it = byName.find(key);
      if (it == byName.end()) throw Error(what + ": optimizer state '" + key + "' is missing");
      if (it->second.sizes() != target->sizes()) throw Error(what + ": optimizer state '" + key + "' has another shape");
      target->copy_(it->second);
    }
  }
  steps_ = steps;
}

}  // namespace hv::nn
