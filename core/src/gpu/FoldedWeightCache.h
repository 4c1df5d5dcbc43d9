// Internal to hv_core: the folded copies of the networks that the batched GPU path runs with fused
// convolutions, made once per weight address, precision and memory layout.
#pragma once

#include "nn/FoldedA2J.h"
#include "nn/FoldedResNet.h"

#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace hv {

namespace nn {
struct ModelNetworks;
}

class FoldedWeightCache {
 public:
  // A2J (in the batch precision) and the student's ResNet (fp32), folded.
  struct Folded {
    int generation = 0;  // a new one for every copy: captured graphs read the old copies' addresses
    std::optional<nn::FoldedA2J> a2j;
    std::optional<nn::FoldedResNet> student;
  };

  explicit FoldedWeightCache(const nn::ModelNetworks& networks) : nets_(networks) {}

  // The copies of the weights now at `address` (WeightAddress::key) in `half` and the memory layout, made
  // on first use. Thread-safe; the reference stays valid until a third kind is asked for.
  const Folded& get(const std::string& address, c10::ScalarType half, bool channelsLast);

 private:
  const nn::ModelNetworks& nets_;
  std::mutex mutex_;
  std::map<std::string, Folded> folded_;  // two at most: the batch precision and an fp32 rerun's
  int generation_ = 0;
};

}  // namespace hv
