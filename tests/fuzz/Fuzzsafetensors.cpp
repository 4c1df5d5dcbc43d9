// A safetensors file (header length, JSON header, offsets, data): tensors whose bytes all lie in the
// file, or an hv::Error.
#include "FuzzInput.h"
#include "SafetensorsFile.h"
#include "hv/core/Error.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("weights.safetensors", data, size);
  try {
    const hv::SafetensorsFile file = hv::SafetensorsFile::read(path);
    for (const auto& [name, tensor] : file.tensors()) {
      if (!tensor.defined()) std::abort();
      // Every byte is read here, in instrumented code, so that ASan sees a tensor that points outside
      // its storage.
      const auto* bytes = static_cast<const std::uint8_t*>(tensor.data_ptr());
      unsigned sum = 0;
      for (size_t i = 0; i < tensor.nbytes(); ++i) sum += bytes[i];
      (void)sum;
    }
  } catch (const hv::Error&) {
  }
  return 0;
}
