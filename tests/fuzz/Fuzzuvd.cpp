// The community's UVD result/label text: matrices or an hv::Error.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/UvdResultFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("result.txt", data, size);
  try {
    (void)hv::UvdResultFile::read(path);
  } catch (const hv::Error&) {
  }
  return 0;
}
