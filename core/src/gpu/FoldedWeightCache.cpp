// The folded-weight cache of the batched GPU path.
#include "gpu/FoldedWeightCache.h"

#include "nn/ModelNetworks.h"

namespace hv {

const FoldedWeightCache::Folded& FoldedWeightCache::get(const std::string& address, c10::ScalarType half,
                                                        bool channelsLast) {
  const c10::MemoryFormat format = channelsLast ? c10::MemoryFormat::ChannelsLast : c10::MemoryFormat::Contiguous;
  const std::string source = address + "/" + c10::toString(half) + "/" + (channelsLast ? "nhwc" : "nchw");
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = folded_.find(source);
  if (found == folded_.end()) {
    if (folded_.size() >= 2) folded_.clear();  // the weights moved: the old copies are of no more use
    found = folded_.emplace(source, Folded()).first;
    Folded& f = found->second;
    f.a2j.emplace(*nets_.a2j, half, format);
    if (nets_.student) f.student.emplace(nets_.student->backbone(), torch::kFloat, format);
    f.generation = ++generation_;
  }
  return found->second;
}

}  // namespace hv
