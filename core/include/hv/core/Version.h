// Versions of HandView and of the libraries this build uses, for --version and About boxes.
#pragma once

#include <string>

namespace hv {

std::string handViewVersion();
std::string torchVersion();
// Whether this build compiled the CUDA kernels, and whether a GPU is usable right now.
bool builtWithCuda();
bool cudaUsable();

}  // namespace hv
