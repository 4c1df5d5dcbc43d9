// Moving weights between torch modules and safetensors files under the official state-dict names.
#pragma once

#include "SafetensorsFile.h"

#include <torch/nn/module.h>
#include <string>
#include <utility>
#include <vector>

namespace hv::nn {

// The module's parameters and buffers in PyTorch's state_dict order, each name prefixed with `prefix`.
std::vector<std::pair<std::string, torch::Tensor>> moduleState(const torch::nn::Module& module,
                                                               const std::string& prefix);

// Copies prefix + name of every module tensor from `file` (F16/BF16 converted to the module's F32).
// Strict: a missing tensor, a shape mismatch, or a file tensor under `prefix` the module does not have
// is an hv::Error naming the file and the tensor. Returns the number of tensors loaded.
int loadModuleState(torch::nn::Module& module, const SafetensorsFile& file, const std::string& prefix);

}  // namespace hv::nn
