// Build and runtime versions.
#include "hv/core/Version.h"

#include "hv/core/ViewRenderer.h"

#include <ATen/Context.h>
#include <torch/version.h>

namespace hv {

std::string handViewVersion() { return HV_VERSION; }
std::string torchVersion() { return TORCH_VERSION; }

bool builtWithCuda() {
#ifdef HV_HAVE_CUDA
  return true;
#else
  return false;
#endif
}

bool cudaUsable() { return ViewRenderer::cudaAvailable() && at::hasCUDA(); }

}  // namespace hv
