// The procedural hand as a recording, generated frame by frame on demand: `synth:SEED:FRAMES`
// (`synth:1000003:2000` is the held-out synthetic test set) opens where any recording path is accepted.
#pragma once

#include "hv/core/SyntheticRecording.h"
#include "hv/io/RecordingSource.h"

namespace hv {

class SyntheticRecordingSource : public RecordingSource {
 public:
  explicit SyntheticRecordingSource(SyntheticRecordingOptions options) : recording_(options) {}
  // "synth:SEED:FRAMES[:sequence][:clutter=LIST]" (SceneClutter::fromNames); hv::Error naming the text
  // when it is malformed.
  static std::unique_ptr<SyntheticRecordingSource> fromUri(const std::string& uri);
  static bool isUri(const std::string& path) { return path.rfind("synth:", 0) == 0; }

  std::string name() const override { return recording_.name(); }
  int frameCount() const override { return recording_.frameCount(); }
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override { return recording_.camera(); }
  std::string jointLayout() const override;

 private:
  SyntheticRecording recording_;
};

}  // namespace hv
