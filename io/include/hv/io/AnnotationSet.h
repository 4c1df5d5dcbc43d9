// What an annotator recorded about a recording: per-frame tags, notes, flags and corrected joints, kept in a
// JSON sidecar next to the recording (docs/formats.md) and exportable as ground truth.
#pragma once

#include "hv/core/CameraIntrinsics.h"

#include <Eigen/Core>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hv {

class RecordingSource;

struct FrameAnnotation {
  std::set<std::string> tags;
  std::string note;
  bool flagged = false;
  std::optional<Eigen::MatrixX3d> jointsXyzMm;  // corrected joints, original camera (mm), layout of the set
  std::vector<bool> visible;                    // per joint, with jointsXyzMm: false = hidden in the depth image
  std::string jointsFrom;                       // where the correction started: fused, truth, previous, ...

  bool empty() const { return tags.empty() && note.empty() && !flagged && !jointsXyzMm; }
  // Whether a frame filter of the studio's timeline picks this annotation: "annotated", "flagged",
  // "corrected" or "tag:NAME" ("all" and unknown filters pick none: every frame is shown anyway).
  bool matches(const std::string& filter) const;
  bool operator==(const FrameAnnotation& other) const;
  bool operator!=(const FrameAnnotation& other) const { return !(*this == other); }
};

class AnnotationSet {
 public:
  static constexpr const char* kFormat = "handview-annotations";
  // The tag list a new sidecar starts with; the annotator can add more.
  static const std::vector<std::string>& defaultTags();

  std::string recording;  // the recording as it was opened, for readers of the file
  int frameCount = 0;
  std::string jointLayout;                           // of every frame's corrected joints
  std::vector<std::string> tagList = defaultTags();  // the editable vocabulary, in display order

  // The frame's annotation (an empty one when it has none).
  const FrameAnnotation& frame(int index) const;
  // Stores it (an empty annotation removes the frame); hv::Error for a frame outside the recording or
  // joints that do not fit the layout.
  void setFrame(int index, const FrameAnnotation& annotation);
  const std::map<int, FrameAnnotation>& frames() const { return frames_; }
  std::vector<int> correctedFrames() const;  // frames with corrected joints, in order

  std::string toJson() const;
  // Strict: unknown fields, wrong types, frames out of range or twice, joint rows that do not fit the
  // layout are hv::Errors naming `what` (the file) and the frame.
  static AnnotationSet fromJson(const std::string& text, const std::string& what);
  static AnnotationSet read(const std::string& path);
  // Atomically (temporary file, flushed to disk, renamed): an interrupted save leaves the old file whole.
  void write(const std::string& path) const;

  // "<recording>.annotations.json" beside a file or folder; synth:SEED:FRAMES -> "synth-SEED-FRAMES.annotations.json".
  static std::string sidecarPath(const std::string& recordingPath);
  // Size and content hash of a file ("" when it does not exist): how a writer notices that someone else
  // changed the file since it was read.
  static std::string fingerprint(const std::string& path);

  // The corrected joints as ground truth: UVD text in `camera`, one line per corrected frame in frame order...
  void writeUvd(const std::string& path, const CameraIntrinsics& camera) const;
  // ...and a HandView recording of those frames (their depth, the corrections as ground truth).
  void writeRecording(const std::string& directory, const RecordingSource& source) const;

 private:
  void check(int index, const FrameAnnotation& annotation, const std::string& what) const;
  std::map<int, FrameAnnotation> frames_;
};

}  // namespace hv
