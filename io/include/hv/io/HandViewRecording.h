// Our recording format (docs/formats.md): recording.json + 16-bit depth PNGs + optional ground truth.
#pragma once

#include "hv/io/RecordingSource.h"

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

namespace hv {

class HandViewRecording : public RecordingSource {
 public:
  static constexpr const char* kManifest = "recording.json";

  // Reads and validates DIR/recording.json (unknown fields, wrong types, a camera beyond
  // DepthImageFile::kMaxSide, missing frame files, ground truth of the wrong size or not in front of the
  // camera are errors naming the file and the frame). A depth PNG is checked when its frame is first read,
  // and an error then names that PNG.
  explicit HandViewRecording(const std::string& directory);

  std::string name() const override { return name_; }
  int frameCount() const override { return static_cast<int>(frames_.size()); }
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  std::string jointLayout() const override { return layout_; }

  // Writes a recording of `frames` (all with the same camera; ground truth optional but all-or-none).
  // A folder that already holds a recording is an error, and nothing is written: its frames would be
  // overwritten one by one, and an export into the recording being read would destroy it.
  static void write(const std::string& directory, const std::string& name, const std::vector<DepthFrame>& frames);
  // The same, one frame at a time: frameAt(i) is asked for i = 0 .. count-1 and each is written at once,
  // so that long synthetic recordings never sit in memory whole. `replace` writes over a recording
  // already there (for a source that does not read from it).
  static void write(const std::string& directory, const std::string& name, int count,
                    const std::function<DepthFrame(int)>& frameAt, bool replace = false);

 private:
  struct Frame {
    std::string depthFile;
    std::optional<Eigen::MatrixX3d> joints;
  };
  std::string directory_, name_, layout_;
  CameraIntrinsics intrinsics_;
  std::vector<Frame> frames_;
  mutable std::mutex cacheMutex_;
  mutable std::map<int, DepthFrame> cache_;  // the last few frames read, for scrubbing back and forth
  mutable std::deque<int> cacheOrder_;       // oldest first
};

}  // namespace hv
