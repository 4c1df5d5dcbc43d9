// Summarises a sidecar (per tag, flagged, corrected) and exports the corrected joints.
#include "AnnotationsCommand.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Json.h"
#include "hv/io/AnnotationSet.h"
#include "hv/io/RecordingSource.h"

#include <iostream>
#include <map>

AnnotationsCommand::AnnotationsCommand(CLI::App& app) {
  command_ =
      app.add_subcommand("annotations", "Summarise a recording's annotations; export corrected joints as ground truth");
  command_->footer(
      "The studio keeps annotations in RECORDING.annotations.json (docs/formats.md).\n"
      "Examples:\n  handview annotations recordings/session1 --tag occlusion       # the frames tagged 'occlusion'\n"
      "  handview annotations recordings/session1 --uvd fixed.txt --recording-out fixed/\n"
      "  handview eval --dataset generic --gt fixed/ --pred fixed.txt");
  command_->add_option("RECORDING", recording_, "The annotated recording")->required();
  command_->add_option("--sidecar", sidecar_, "The annotation file (default: RECORDING.annotations.json)");
  command_->add_option("--tag", tag_, "List the frames with this tag");
  command_->add_option("--uvd", uvd_, "Write the corrected joints as UVD text (one line per corrected frame)");
  command_->add_option("--recording-out", recordingOut_,
                       "Write the corrected frames as a HandView recording with them as ground truth");
  command_->add_flag("--json", json_, "Print one JSON document");
}

int AnnotationsCommand::run() const {
  const std::string path = sidecar_.empty() ? hv::AnnotationSet::sidecarPath(recording_) : sidecar_;
  if (!hv::FileSystem::exists(path))
    throw hv::Error(path + ": no annotations (annotate in handview-studio, or pass --sidecar)");
  const hv::AnnotationSet set = hv::AnnotationSet::read(path);
  std::map<std::string, int> perTag;
  int flagged = 0;
  std::vector<int> withTag;
  for (const auto& [index, a] : set.frames()) {
    for (const std::string& t : a.tags) ++perTag[t];
    flagged += a.flagged;
    if (!tag_.empty() && a.tags.count(tag_)) withTag.push_back(index);
  }
  const std::vector<int> corrected = set.correctedFrames();
  if (!uvd_.empty() || !recordingOut_.empty()) {
    const auto recording = hv::openRecording(recording_);
    if (!uvd_.empty()) set.writeUvd(uvd_, recording->intrinsics());
    if (!recordingOut_.empty()) set.writeRecording(recordingOut_, *recording);
  }
  if (json_) {
    hv::Json out;
    out["sidecar"] = path;
    out["frames"] = set.frameCount;
    out["annotated_frames"] = static_cast<int>(set.frames().size());
    out["flagged_frames"] = flagged;
    hv::Json list = hv::Json::array();
    for (int i : corrected) list.emplace_back(i);
    out["corrected_frames"] = std::move(list);
    out["tags"] = hv::Json::object();
    for (const auto& [t, n] : perTag) out["tags"][t] = n;
    if (!tag_.empty()) {
      hv::Json frames = hv::Json::array();
      for (int i : withTag) frames.emplace_back(i);
      out["frames_with_tag"] = std::move(frames);
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << path << ": " << set.frames().size() << " of " << set.frameCount << " frames annotated, " << flagged
            << " flagged, " << corrected.size() << " with corrected joints\n";
  for (const auto& [t, n] : perTag) std::cout << "  " << t << ": " << n << "\n";
  if (!tag_.empty()) {
    std::cout << "frames tagged '" << tag_ << "':";
    for (int i : withTag) std::cout << " " << i;
    std::cout << "\n";
  }
  if (!uvd_.empty()) std::cout << "wrote " << corrected.size() << " frames of corrected joints to " << uvd_ << "\n";
  if (!recordingOut_.empty()) std::cout << "wrote the corrected recording " << recordingOut_ << "\n";
  return 0;
}
