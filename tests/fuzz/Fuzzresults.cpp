// JSON results as `handview merge` and the studio read them: FrameResults::readJson, merge, the studio's
// AnalysedFrame::fromResult and the selection over it; and what is written back reads again the same.
#include "FuzzInput.h"
#include "hv/core/Error.h"
#include "hv/io/AnalysedFrame.h"
#include "hv/io/FrameResultsFile.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = hv::fuzz::writeInput("results.json", data, size);
  hv::FrameResults results;
  try {
    results = hv::FrameResults::readJson(path);
  } catch (const hv::Error&) {
    return 0;
  }
  try {
    (void)hv::FrameResults::merge({results}, {path});
  } catch (const hv::Error&) {
  }
  for (const hv::FrameResult& f : results.frames) {
    try {
      const hv::AnalysedFrame a = hv::AnalysedFrame::fromResult(f, results.camera, {280, 280, 280}, std::nullopt);
      for (const hv::Selector selector : {hv::Selector::Teacher, hv::Selector::Student, hv::Selector::Uniform}) {
        hv::SelectionOptions selection;
        selection.selector = selector;
        (void)a.result(selection, true);
        (void)a.errorMm(selection);
      }
    } catch (const hv::Error&) {
    }
  }
  // merge writes what it read: that must work, and read back as the same document.
  const std::string again = hv::FileSystem::join(hv::fuzz::folder(), "written.json");
  hv::FrameResults::writeJson(again, results);
  const std::string once = hv::fuzz::readFile(again);
  hv::FrameResults::writeJson(again, hv::FrameResults::readJson(again));
  if (hv::fuzz::readFile(again) != once) std::abort();
  return 0;
}
