// What the programs ship beside themselves: the bundled model, the demo recording, the checkpoint converter
// and the translations. An installed program finds them under <prefix>/share/handview, located from its own
// path (so a package or a staging folder works wherever it lands); a program run from the build tree, which
// has no such folder beside it, finds them in the source tree it was built from.
#pragma once

#include <string>

namespace hv {

class InstalledData {
 public:
  // <prefix>/share/handview when this program runs from <prefix>/bin and that folder exists, else "".
  static std::string installedDataDirectory();
  // models/handview-synth-r18 ($HANDVIEW_MODEL overrides it).
  static std::string bundledModelDirectory();
  // The 150-frame synthetic demo recording.
  static std::string demoRecordingDirectory();
  // tools/convert_official_checkpoint.py, run by `handview convert`.
  static std::string converterScript();
  // The compiled .qm translations of the studio; "" when running from the build tree (they are embedded).
  static std::string translationsDirectory();
};

}  // namespace hv
