// The processor the networks run on, and its names on the command line and in result files.
#pragma once

#include <string>

namespace hv {

enum class Device { Cpu, Cuda };

std::string deviceName(Device d);                // "cpu", "cuda"
Device deviceFromName(const std::string& name);  // hv::Error for any other name
// CUDA where this build has its kernels and LibTorch sees a GPU, else the CPU.
Device fastestDevice();

}  // namespace hv
