// The annotation sidecar: strict JSON, atomic saves, and the corrections exported as ground truth.
#include "hv/io/AnnotationSet.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/io/UvdResultFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace hv {

bool FrameAnnotation::operator==(const FrameAnnotation& o) const {
  if (tags != o.tags || note != o.note || flagged != o.flagged || visible != o.visible || jointsFrom != o.jointsFrom)
    return false;
  if (jointsXyzMm.has_value() != o.jointsXyzMm.has_value()) return false;
  return !jointsXyzMm || (jointsXyzMm->rows() == o.jointsXyzMm->rows() && *jointsXyzMm == *o.jointsXyzMm);
}

const std::vector<std::string>& AnnotationSet::defaultTags() {
  static const std::vector<std::string> tags = {"occlusion",    "missing depth", "wrong crop",    "self-contact",
                                                "sensor noise", "bad label",     "object in hand"};
  return tags;
}

bool FrameAnnotation::matches(const std::string& filter) const {
  if (empty()) return false;
  if (filter == "annotated") return true;
  if (filter == "flagged") return flagged;
  if (filter == "corrected") return jointsXyzMm.has_value();
  const std::string tag = "tag:";
  return filter.compare(0, tag.size(), tag) == 0 && tags.count(filter.substr(tag.size())) > 0;
}

const FrameAnnotation& AnnotationSet::frame(int index) const {
  static const FrameAnnotation none;
  const auto it = frames_.find(index);
  return it == frames_.end() ? none : it->second;
}

void AnnotationSet::check(int index, const FrameAnnotation& a, const std::string& what) const {
  const std::string where = what + ": frame " + std::to_string(index);
  if (index < 0 || (frameCount > 0 && index >= frameCount)) {
    throw Error(where + " is outside the recording (" + std::to_string(frameCount) + " frames)");
  }
  if (!a.jointsXyzMm) return;
  if (jointLayout.empty()) throw Error(where + ": corrected joints need the set's joint layout");
  const int joints = JointLayout::byName(jointLayout).jointCount();
  if (a.jointsXyzMm->rows() != joints) {
    throw Error(where + ": " + std::to_string(a.jointsXyzMm->rows()) + " corrected joints, the " + jointLayout +
                " layout has " + std::to_string(joints));
  }
  if (!a.jointsXyzMm->allFinite()) throw Error(where + ": a corrected joint is not a finite number");
  if (static_cast<int>(a.visible.size()) != joints)
    throw Error(where + ": the visibility list must have one entry per joint");
}

void AnnotationSet::setFrame(int index, const FrameAnnotation& annotation) {
  check(index, annotation, "annotations");
  if (annotation.empty())
    frames_.erase(index);
  else
    frames_[index] = annotation;
}

std::vector<int> AnnotationSet::correctedFrames() const {
  std::vector<int> out;
  for (const auto& [index, a] : frames_) {
    if (a.jointsXyzMm) out.push_back(index);
  }
  return out;
}

std::string AnnotationSet::toJson() const {
  Json root = {{"format", kFormat},           {"version", 1},   {"recording", recording}, {"frame_count", frameCount},
               {"joint_layout", jointLayout}, {"tags", tagList}};
  Json& list = root["frames"] = Json::array();
  for (const auto& [index, a] : frames_) {
    Json f = {{"frame", index}, {"tags", a.tags}, {"note", a.note}, {"flagged", a.flagged}};
    if (a.jointsXyzMm) {
      Json joints = Json::array(), visible = Json::array();
      for (Eigen::Index j = 0; j < a.jointsXyzMm->rows(); ++j) {
        const auto row = a.jointsXyzMm->row(j);
        joints.push_back({row.x(), row.y(), row.z()});
        visible.push_back(static_cast<bool>(a.visible[static_cast<size_t>(j)]));
      }
      f["joints_xyz_mm"] = std::move(joints);
      f["visible"] = std::move(visible);
      f["joints_from"] = a.jointsFrom;
    }
    list.push_back(std::move(f));
  }
  return root.dump(1) + "\n";
}

namespace {
void onlyKeys(const Json& object, const std::vector<std::string>& allowed, const std::string& what) {
  if (!object.is_object()) throw Error(what + ": must be a JSON object");
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw Error(what + ": unknown field '" + key + "'");
  }
}
}  // namespace

AnnotationSet AnnotationSet::fromJson(const std::string& text, const std::string& what) {
  const Json root = parseJson(text, what);
  onlyKeys(root, {"format", "version", "recording", "frame_count", "joint_layout", "tags", "frames"}, what);
  AnnotationSet set;
  readJson(what, [&] {
    if (jsonField<std::string>(root, "format") != kFormat) throw Error(what + ": not a HandView annotation file");
    if (jsonField<std::int64_t>(root, "version") != 1)
      throw Error(what + ": unsupported version (this HandView reads 1)");
    set.recording = jsonField<std::string>(root, "recording");
    const std::int64_t frameCount = jsonField<std::int64_t>(root, "frame_count");
    if (frameCount < 0) throw Error(what + ": frame_count is negative");
    if (frameCount > std::numeric_limits<int>::max())
      throw Error(what + ": frame_count " + std::to_string(frameCount) + " is out of range");
    set.frameCount = static_cast<int>(frameCount);
    set.jointLayout = jsonField<std::string>(root, "joint_layout");
    if (!set.jointLayout.empty()) JointLayout::byName(set.jointLayout);  // throws for an unknown layout
    set.tagList = jsonField<std::vector<std::string>>(root, "tags");
    const Json& frames = root.at("frames");
    if (!frames.is_array()) throw Error(what + ": frames must be an array");
    for (const Json& f : frames) {
      const std::string fw = what + ": frames[]";
      onlyKeys(f, {"frame", "tags", "note", "flagged", "joints_xyz_mm", "visible", "joints_from"}, fw);
      // Taken as an int unchecked, frame 4294967297 would land on frame 1.
      const std::int64_t frame = jsonField<std::int64_t>(f, "frame");
      if (frame < 0 || frame > std::numeric_limits<int>::max()) {
        throw Error(what + ": frame " + std::to_string(frame) + " is outside the recording");
      }
      const int index = static_cast<int>(frame);
      const std::string where = what + ": frame " + std::to_string(index);
      if (set.frames_.count(index)) throw Error(where + " is annotated twice");
      FrameAnnotation a;
      a.tags = jsonField<std::set<std::string>>(f, "tags");
      a.note = jsonField<std::string>(f, "note");
      a.flagged = jsonField<bool>(f, "flagged");
      if (f.contains("joints_xyz_mm")) {
        const Json& rows = f.at("joints_xyz_mm");
        if (!rows.is_array()) throw Error(where + ": joints_xyz_mm must be an array");
        Eigen::MatrixX3d joints(static_cast<Eigen::Index>(rows.size()), 3);
        for (size_t j = 0; j < rows.size(); ++j) {
          const Json& xyz = rows[j];
          if (!xyz.is_array() || xyz.size() != 3)
            throw Error(where + ": joint " + std::to_string(j) + " needs x, y, z");
          for (int c = 0; c < 3; ++c)
            joints(static_cast<Eigen::Index>(j), c) = xyz[static_cast<size_t>(c)].get<double>();
        }
        a.jointsXyzMm = joints;
        a.visible = jsonField<std::vector<bool>>(f, "visible");
        a.jointsFrom = jsonField<std::string>(f, "joints_from");
      } else if (f.contains("visible") || f.contains("joints_from")) {
        throw Error(where + ": visible and joints_from belong to corrected joints (joints_xyz_mm)");
      }
      set.check(index, a, what);
      if (!a.empty()) set.frames_[index] = std::move(a);
    }
  });
  return set;
}

AnnotationSet AnnotationSet::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": missing or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  return fromJson(text.str(), path);
}

void AnnotationSet::write(const std::string& path) const { AtomicFile::writeText(path, toJson()); }

std::string AnnotationSet::sidecarPath(const std::string& recordingPath) {
  std::string base = recordingPath;
  if (base.rfind("synth:", 0) == 0) std::replace(base.begin(), base.end(), ':', '-');
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  return base + ".annotations.json";
}

std::string AnnotationSet::fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::uint64_t hash = 1469598103934665603ull, size = 0;  // FNV-1a, 64 bit
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i)
      hash = (hash ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
    size += static_cast<std::uint64_t>(in.gcount());
  }
  char text[48];
  std::snprintf(text, sizeof text, "%llu:%016llx", static_cast<unsigned long long>(size),
                static_cast<unsigned long long>(hash));
  return text;
}

void AnnotationSet::writeUvd(const std::string& path, const CameraIntrinsics& camera) const {
  const std::vector<int> corrected = correctedFrames();
  if (corrected.empty()) throw Error(path + ": no frame has corrected joints to export");
  std::vector<Eigen::MatrixX3d> uvd;
  for (int index : corrected) {
    const Eigen::MatrixX3d& xyz = *frame(index).jointsXyzMm;
    Eigen::MatrixX3d m(xyz.rows(), 3);
    for (Eigen::Index j = 0; j < xyz.rows(); ++j) m.row(j) = camera.xyzToUvd(xyz.row(j).transpose()).transpose();
    uvd.push_back(m);
  }
  UvdResultFile::write(path, uvd);
}

void AnnotationSet::writeRecording(const std::string& directory, const RecordingSource& source) const {
  const std::vector<int> corrected = correctedFrames();
  if (corrected.empty()) throw Error(directory + ": no frame has corrected joints to export");
  if (frameCount > 0 && source.frameCount() != frameCount) {
    throw Error(directory + ": the annotations are for " + std::to_string(frameCount) + " frames, the recording has " +
                std::to_string(source.frameCount()));
  }
  HandViewRecording::write(directory, source.name() + " (corrected)", static_cast<int>(corrected.size()), [&](int i) {
    DepthFrame f = source.frame(corrected[static_cast<size_t>(i)]);
    f.groundTruthXyzMm = *frame(corrected[static_cast<size_t>(i)]).jointsXyzMm;
    f.layoutName = jointLayout;
    return f;
  });
}

}  // namespace hv
