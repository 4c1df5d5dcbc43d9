#include "nn/Adam.h"

#include "hv/core/Error.h"

#include <torch/torch.h>
#include <map>
#include <sstream>
#include <type_traits>

namespace hv::nn {
namespace {

std::vector<torch::Tensor> tensorsOf(const std::vector<std::pair<std::string, torch::Tensor>>& named) {
  std::vector<torch::Tensor> out;
  for (const auto& [name, p] : named) out.push_back(p);
  return out;
}

// torch::optim keys its per-parameter state by the parameter's TensorImpl: LibTorch 1.13 (Debian) as the
// pointer printed to a string, later versions (PyTorch's wheels on the GPU machine) as the pointer itself.
template <class Key>
Key stateKey(const torch::Tensor& parameter) {
  if constexpr (std::is_same_v<Key, std::string>) {
    std::ostringstream s;
    s << parameter.unsafeGetTensorImpl();
    return s.str();
  } else {
    return static_cast<Key>(parameter.unsafeGetTensorImpl());
  }
}

using StateMap = std::decay_t<decltype(std::declval<torch::optim::Optimizer&>().state())>;
using StateKey = StateMap::key_type;

}  // namespace

Adam::Adam(std::vector<std::pair<std::string, torch::Tensor>> parameters, double learningRate, double weightDecay)
    : parameters_(std::move(parameters)),
      adam_(tensorsOf(parameters_), torch::optim::AdamOptions(learningRate).weight_decay(weightDecay)) {}

void Adam::zeroGrad() {
  for (auto& [name, p] : parameters_) {
    if (p.grad().defined()) p.mutable_grad() = torch::Tensor();
  }
}

void Adam::step() { adam_.step(); }

void Adam::setLearningRate(double lr) {
  for (auto& group : adam_.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

double Adam::learningRate() const {
  return static_cast<const torch::optim::AdamOptions&>(adam_.param_groups().front().options()).lr();
}

const torch::optim::AdamParamState* Adam::stateOf(const torch::Tensor& parameter) const {
  const auto it = adam_.state().find(stateKey<StateKey>(parameter));
  return it == adam_.state().end() ? nullptr : static_cast<const torch::optim::AdamParamState*>(it->second.get());
}

std::vector<std::pair<std::string, torch::Tensor>> Adam::state() const {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& [name, p] : parameters_) {
    const torch::optim::AdamParamState* s = stateOf(p);
    const torch::Tensor none = torch::zeros(p.sizes(), p.options().device(torch::kCPU));
    out.emplace_back("adam.m." + name, s ? s->exp_avg().to(torch::kCPU) : none);
    out.emplace_back("adam.v." + name, s ? s->exp_avg_sq().to(torch::kCPU) : none);
  }
  return out;
}

void Adam::loadState(const std::vector<std::pair<std::string, torch::Tensor>>& tensors, std::int64_t steps,
                     const std::string& what) {
  const std::map<std::string, torch::Tensor> byName(tensors.begin(), tensors.end());
  auto moment = [&](const std::string& key, const torch::Tensor& p) {
    const auto it = byName.find(key);
    if (it == byName.end()) throw Error(what + ": optimizer state '" + key + "' is missing");
    if (it->second.sizes() != p.sizes()) throw Error(what + ": optimizer state '" + key + "' has another shape");
    return torch::zeros_like(p, torch::MemoryFormat::Preserve).copy_(it->second);
  };
  torch::NoGradGuard noGrad;
  for (const auto& [name, p] : parameters_) {
    auto state = std::make_unique<torch::optim::AdamParamState>();
    state->step(steps);
    state->exp_avg(moment("adam.m." + name, p));
    state->exp_avg_sq(moment("adam.v." + name, p));
    adam_.state()[stateKey<StateKey>(p)] = std::move(state);
  }
}

}  // namespace hv::nn
