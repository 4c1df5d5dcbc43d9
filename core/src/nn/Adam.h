// The trainer's optimiser: LibTorch's torch::optim::Adam (L2 weight decay, amsgrad off) over named parameters,
// so that its state saves into our safetensors checkpoints under the parameters' own names (docs/building.md:
// torch::optim's own archives depend on LibTorch's serializer and its internal keys).
#pragma once

#include <torch/optim/adam.h>
#include <torch/types.h>

#include <string>
#include <utility>
#include <vector>

namespace hv::nn {

class Adam {
 public:
  Adam(std::vector<std::pair<std::string, torch::Tensor>> parameters, double learningRate, double weightDecay);

  // Gradients back to none (torch::optim's zero_grad in LibTorch 1.13 zeroes them instead, and Adam would then
  // move a parameter that got no gradient this step); step() leaves parameters without one alone.
  void zeroGrad();
  void step();
  void setLearningRate(double lr);
  double learningRate() const;

  // "adam.m.<name>", "adam.v.<name>" (CPU copies; zeros for a parameter that has had no step yet).
  std::vector<std::pair<std::string, torch::Tensor>> state() const;
  // Restores what state() gave as of `steps` steps; hv::Error naming `what` when a tensor is missing or has
  // another shape.
  void loadState(const std::vector<std::pair<std::string, torch::Tensor>>& tensors, std::int64_t steps,
                 const std::string& what);

 private:
  const torch::optim::AdamParamState* stateOf(const torch::Tensor& parameter) const;

  std::vector<std::pair<std::string, torch::Tensor>> parameters_;
  torch::optim::Adam adam_;
};

}  // namespace hv::nn
