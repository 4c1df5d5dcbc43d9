// A sequence of depth frames from any supported format, read lazily; openRecording() picks the format.
#pragma once

#include "hv/core/DepthFrame.h"

#include <memory>
#include <optional>
#include <string>

namespace hv {

class RecordingSource {
 public:
  virtual ~RecordingSource() = default;
  virtual std::string name() const = 0;
  virtual int frameCount() const = 0;
  // Frame i (0-based) in mm with intrinsics and, when the format has it, ground truth. Throws hv::Error
  // naming the file and the problem; frames are read on demand, never the whole recording at once.
  // Several threads may read frames at once (RecordingAnalyzer::analyzeBatch does).
  virtual DepthFrame frame(int index) const = 0;
  virtual CameraIntrinsics intrinsics() const = 0;
  virtual std::string jointLayout() const { return {}; }  // empty without ground truth
};

// A HandView recording folder (recording.json), a folder of 16-bit depth PNGs, one depth PNG, or the
// procedural hand as synth:SEED:FRAMES[:sequence].
// `camera` overrides the camera of PNG folders and images (default: the preset of their image size).
std::unique_ptr<RecordingSource> openRecording(const std::string& path,
                                               const std::optional<CameraIntrinsics>& camera = std::nullopt);

}  // namespace hv
