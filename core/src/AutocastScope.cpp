#include "AutocastScope.h"

#include <ATen/autocast_mode.h>
#include <torch/version.h>

namespace hv {
namespace {
void setAutocast(bool enabled, c10::ScalarType dtype) {
#if TORCH_VERSION_MAJOR > 2 || (TORCH_VERSION_MAJOR == 2 && TORCH_VERSION_MINOR >= 4)
  at::autocast::set_autocast_dtype(at::kCUDA, dtype);
  at::autocast::set_autocast_enabled(at::kCUDA, enabled);
#else
  at::autocast::set_autocast_gpu_dtype(dtype);
  at::autocast::set_enabled(enabled);
#endif
}
}  // namespace

AutocastScope::AutocastScope(bool on, c10::ScalarType dtype) : on_(on && dtype != c10::kFloat) {
  if (on_) setAutocast(true, dtype);
}

AutocastScope::~AutocastScope() {
  if (!on_) return;
  setAutocast(false, c10::kBFloat16);
  at::autocast::clear_cache();  // the casts of the weights it made for this pass
}

}  // namespace hv
