#include "hv/io/SyntheticRecordingSource.h"

#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"

#include <sstream>

namespace hv {

std::unique_ptr<SyntheticRecordingSource> SyntheticRecordingSource::fromUri(const std::string& uri) {
  std::vector<std::string> parts;
  std::stringstream s(uri);
  for (std::string part; std::getline(s, part, ':');) parts.push_back(part);
  const std::string usage = ": a synthetic recording is written synth:SEED:FRAMES[:sequence][:clutter=LIST]";
  if (parts.size() < 3 || parts.size() > 5 || parts[0] != "synth") throw Error(uri + usage);
  bool sequence = false;
  SceneClutter clutter;
  for (size_t k = 3; k < parts.size(); ++k) {
    if (parts[k] == "sequence" && k == 3) {
      sequence = true;
    } else if (parts[k].rfind("clutter=", 0) == 0 && k + 1 == parts.size()) {
      try {
        clutter = SceneClutter::fromNames(parts[k].substr(8));
      } catch (const Error& e) {
        throw Error(uri + ": " + e.what());
      }
    } else {
      throw Error(uri + usage);
    }
  }
  SyntheticRecordingOptions o;
  try {
    size_t used = 0;
    o.seed = std::stoull(parts[1], &used);
    if (used != parts[1].size()) throw std::invalid_argument("seed");
    o.frames = std::stoi(parts[2], &used);
    if (used != parts[2].size() || o.frames < 1) throw std::invalid_argument("frames");
  } catch (const std::logic_error&) {
    throw Error(uri + ": SEED and FRAMES must be whole numbers, FRAMES at least 1");
  }
  o.sequence = sequence;
  o.clutter = clutter;
  return std::make_unique<SyntheticRecordingSource>(o);
}

DepthFrame SyntheticRecordingSource::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name() + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  return recording_.frame(index);
}

std::string SyntheticRecordingSource::jointLayout() const { return JointLayout::handView21().name; }

}  // namespace hv
