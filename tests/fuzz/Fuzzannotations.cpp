// An annotation sidecar (RECORDING.annotations.json), strictly validated: either a set that writes back
// and reads again to the same JSON, or an hv::Error.
#include "hv/core/Error.h"
#include "hv/io/AnnotationSet.h"

#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hv::AnnotationSet set = hv::AnnotationSet::fromJson(text, "fuzz input");
    const std::string once = set.toJson();
    if (hv::AnnotationSet::fromJson(once, "written back").toJson() != once) std::abort();  // not a round trip
  } catch (const hv::Error&) {
  }
  return 0;
}
