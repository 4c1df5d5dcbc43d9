#include "hv/io/SyntheticRecordingSource.h"

#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"

#include <sstream>

namespace hv {

std::unique_ptr<SyntheticRecordingSource> SyntheticRecordingSource::fromUri(const std::string& uri) {
  std::vector<std::string> parts;
  std::stringstream s(uri);
  for (std::string part; std::getline(s, part, ':');) parts.push_back(part);
  const bool sequence = parts.size() == 4 && parts[3] == "sequence";
  if (parts.size() < 3 || parts.size() > 4 || parts[0] != "synth" || (parts.size() == 4 && !sequence)) {
    throw Error(uri + ": a synthetic recording is written synth:SEED:FRAMES or synth:SEED:FRAMES:sequence");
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
