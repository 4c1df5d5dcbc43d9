// Device names and the choice of the fastest device.
#include "hv/core/Device.h"

#include "hv/core/Error.h"
#include "hv/core/Version.h"

namespace hv {

std::string deviceName(Device d) { return d == Device::Cuda ? "cuda" : "cpu"; }

Device deviceFromName(const std::string& name) {
  if (name == "cpu") return Device::Cpu;
  if (name == "cuda") return Device::Cuda;
  throw Error("unknown device '" + name + "' (known: cpu, cuda)");
}

Device fastestDevice() { return cudaUsable() ? Device::Cuda : Device::Cpu; }

}  // namespace hv
