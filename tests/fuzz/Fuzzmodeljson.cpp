// A model bundle's model.json (its weight files are absent): a strict refusal as an hv::Error, never
// another exception or a crash, also when it names odd weight files, layouts or backbones.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/core/ModelBundle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  hv::fuzz::writeInput("model.json", data, size);
  try {
    (void)hv::ModelBundle::load(hv::fuzz::folder());
  } catch (const hv::Error&) {
  }
  return 0;
}
