// Adam with L2 weight decay, as torch.optim.Adam computes it, over named parameters so that its state
// saves into safetensors under the parameters' own names (portable across LibTorch versions, unlike the
// optimizer archives of torch::optim).
#pragma once

#include <torch/types.h>

#include <string>
#include <utility>
#include <vector>

namespace hv::nn {

class Adam {
 public:
  Adam(std::vector<std::pair<std::string, torch::Tensor>> parameters, double learningRate, double weightDecay,
       double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);

  void zeroGrad();
  void step();  // parameters without a gradient are left alone
  void setLearningRate(double lr) { lr_ = lr; }
  double learningRate() const { return lr_; }
  std::int64_t stepCount() const { return steps_; }

  // "adam.m.<name>", "adam.v.<name>" (CPU copies) and the step count, for checkpoints.
  std::vector<std::pair<std::string, torch::Tensor>> state() const;
  // Restores what state() gave; hv::Error naming `what` when a tensor is missing or has another shape.
  void loadState(const std::vector<std::pair<std::string, torch::Tensor>>& tensors, std::int64_t steps,
                 const std::string& what);

 private:
  struct Slot {
    std::string name;
    torch::Tensor param, m, v;
  };
  std::vector<Slot> slots_;
  double lr_, weightDecay_, beta1_, beta2_, eps_;
  std::int64_t steps_ = 0;
};

}  // namespace hv::nn
