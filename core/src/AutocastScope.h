// Internal to hv_core: half-precision autocast on CUDA for one forward pass, across LibTorch versions.
#pragma once

#include <c10/core/ScalarType.h>

namespace hv {

class AutocastScope {
 public:
  // dtype kFloat (or on = false) leaves everything in fp32.
  AutocastScope(bool on, c10::ScalarType dtype = c10::kBFloat16);
  ~AutocastScope();
  AutocastScope(const AutocastScope&) = delete;
  AutocastScope& operator=(const AutocastScope&) = delete;

 private:
  bool on_;
};

}  // namespace hv
