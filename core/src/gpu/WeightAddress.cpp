// The weights' address key: an FNV-1a hash of every parameter's and buffer's data pointer.
#include "gpu/WeightAddress.h"

#include "nn/ModelNetworks.h"

#include <cstdint>

namespace hv {

WeightAddress::WeightAddress(const nn::ModelNetworks& nets) {
  using Net = const torch::nn::Module*;
  for (Net net : {static_cast<Net>(nets.a2j.get()), static_cast<Net>(nets.teacher.get()),
                  static_cast<Net>(nets.student ? nets.student.get() : nullptr)}) {
    if (!net) continue;
    for (const at::Tensor& t : net->parameters()) weights_.push_back(t);
    for (const at::Tensor& t : net->buffers()) weights_.push_back(t);
  }
}

std::string WeightAddress::key() const {
  std::uint64_t h = 1469598103934665603ull;
  for (const at::Tensor& t : weights_) h = (h ^ reinterpret_cast<std::uintptr_t>(t.data_ptr())) * 1099511628211ull;
  return std::to_string(h);
}

}  // namespace hv
