// The `.h5` analysis file (what `handview merge`, `compare` and the studio's results and analysis cache
// read), written to a file and opened through HDF5: every frame read, the results under the file's
// selection, or an hv::Error.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("analysis.h5", data, size);
  try {
    const hv::AnalysisFileReader file(path);
    for (int slot = 0; slot < file.size(); ++slot) (void)file.frameAt(slot);
    (void)file.readAll();
    (void)hv::resultsOf(file, true);
  } catch (const hv::Error&) {
  }
  return 0;
}
