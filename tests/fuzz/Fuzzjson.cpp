// Our JSON reading (model.json, recording.json, results files): any input either parses or is an hv::Error.
#include "hv/core/Error.h"
#include "hv/core/Json.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const hv::Json v = hv::parseJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    hv::parseJson(v.dump(), "fuzz round trip");  // what we write we must read back
  } catch (const hv::Error&) {
  }
  return 0;
}
