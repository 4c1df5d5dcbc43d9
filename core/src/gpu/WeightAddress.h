// Internal to hv_core: where the networks' weights now are, as one key for the GPU path's caches.
#pragma once

#include <ATen/core/Tensor.h>
#include <string>
#include <vector>

namespace hv {

namespace nn {
struct ModelNetworks;
}

// A captured graph and the folded copies read the weights where they were: a key that changes whenever
// any of them moves (another device, another memory layout) makes the next batch capture or fold afresh.
class WeightAddress {
 public:
  explicit WeightAddress(const nn::ModelNetworks& networks);
  std::string key() const;

 private:
  // Every parameter and buffer of the networks, as handles: moving a module (to(), set_data()) keeps a
  // tensor's handle and changes its address. Walking the modules for them costs a sizeable share of a
  // batch-1 frame on the GPU; reading 500 addresses from this list does not.
  std::vector<at::Tensor> weights_;
};

}  // namespace hv
