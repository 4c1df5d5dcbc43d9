// State-dict style naming for LibTorch modules.
#include "nn/ModuleWeights.h"

#include "hv/core/Error.h"

#include <torch/torch.h>
#include <set>
#include <sstream>

namespace hv::nn {

std::vector<std::pair<std::string, torch::Tensor>> moduleState(const torch::nn::Module& module,
                                                               const std::string& prefix) {
  std::vector<std::pair<std::string, torch::Tensor>> state;
  // PyTorch's order: each module's own parameters, then its own buffers, depth first.
  for (const auto& item : module.named_modules("", /*include_self=*/true)) {
    const std::string base = item.key().empty() ? prefix : prefix + item.key() + ".";
    for (const auto& p : item.value()->named_parameters(/*recurse=*/false))
      state.emplace_back(base + p.key(), p.value());
    for (const auto& b : item.value()->named_buffers(/*recurse=*/false)) state.emplace_back(base + b.key(), b.value());
  }
  return state;
}

namespace {
std::string shapeText(at::IntArrayRef sizes) {
  std::ostringstream s;
  s << sizes;
  return s.str();
}
}  // namespace

int loadModuleState(torch::nn::Module& module, const SafetensorsFile& file, const std::string& prefix) {
  torch::NoGradGuard noGrad;
  std::set<std::string> used;
  int loaded = 0;
  for (auto& [name, target] : moduleState(module, prefix)) {
    const auto it = file.tensors().find(name);
    if (it == file.tensors().end()) throw Error(file.path() + ": missing tensor '" + name + "'");
    const at::Tensor& source = it->second;
    if (source.sizes() != target.sizes()) {
      throw Error(file.path() + ": tensor '" + name + "' has shape " + shapeText(source.sizes()) +
                  ", the model needs " + shapeText(target.sizes()));
    }
    if (at::isFloatingType(source.scalar_type()) != at::isFloatingType(target.scalar_type())) {
      throw Error(file.path() + ": tensor '" + name + "' has the wrong kind of dtype for the model");
    }
    target.copy_(source.to(target.scalar_type()));
    used.insert(name);
    ++loaded;
  }
  for (const auto& [name, tensor] : file.tensors()) {
    if (name.rfind(prefix, 0) == 0 && !used.count(name)) {
      throw Error(file.path() + ": unexpected tensor '" + name + "' (not part of the model)");
    }
  }
  return loaded;
}

}  // namespace hv::nn
