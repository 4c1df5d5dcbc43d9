// HandView recordings: a strict manifest and lazily read depth frames.
#include "hv/io/HandViewRecording.h"

#include "GroundTruthCheck.h"
#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/io/DepthImageFile.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace hv {

namespace {

constexpr size_t kCachedFrames = 8;

void checkKeys(const Json& object, const std::set<std::string>& known, const std::string& who) {
  if (!object.is_object()) throw Error(who + ": must be a JSON object");
  for (const auto& [key, value] : object.items()) {
    if (!known.count(key)) throw Error(who + ": unknown field '" + key + "'");
  }
}

}  // namespace

HandViewRecording::HandViewRecording(const std::string& directory) : directory_(directory) {
  const std::string manifest = FileSystem::join(directory, kManifest);
  std::ifstream in(manifest, std::ios::binary);
  if (!in) throw Error(manifest + ": missing or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  const Json json = parseJson(text.str(), manifest);
  checkKeys(json, {"format", "version", "name", "camera", "depth_unit_mm", "joint_layout", "frames"}, manifest);
  readJson(manifest, [&] {
    if (jsonField<std::string>(json, "format") != "handview-recording")
      throw Error(manifest + ": not a HandView recording");
    if (jsonField<std::int64_t>(json, "version") != 1) throw Error(manifest + ": unsupported version");
    name_ = jsonField(json, "name", FileSystem::fileName(directory_));
    const Json& camera = json.at("camera");
    const std::string cameraWho = manifest + ": camera";
    checkKeys(camera, {"preset", "fx", "fy", "u0", "v0", "width", "height"}, cameraWho);
    if (camera.contains("preset")) {
      try {
        intrinsics_ = CameraIntrinsics::preset(datasetFromName(jsonField<std::string>(camera, "preset")));
      } catch (const Error& e) {
        throw Error(cameraWho + ": " + e.what());
      }
    }
    intrinsics_.fx = jsonField(camera, "fx", intrinsics_.fx);
    intrinsics_.fy = jsonField(camera, "fy", intrinsics_.fy);
    intrinsics_.u0 = jsonField(camera, "u0", intrinsics_.u0);
    intrinsics_.v0 = jsonField(camera, "v0", intrinsics_.v0);
    auto side = [&](const char* key, int current) {
      if (!camera.contains(key)) return current;
      const std::int64_t n = jsonField<std::int64_t>(camera, key);
      if (n < 1 || n > static_cast<std::int64_t>(DepthImageFile::kMaxSide)) {
        throw Error(cameraWho + ": " + key + " " + std::to_string(n) + " lies outside 1.." +
                    std::to_string(DepthImageFile::kMaxSide));
      }
      return static_cast<int>(n);
    };
    intrinsics_.width = side("width", intrinsics_.width);
    intrinsics_.height = side("height", intrinsics_.height);
    if (!(intrinsics_.fx != 0 && intrinsics_.fy != 0 && intrinsics_.width > 0 && intrinsics_.height > 0)) {
      throw Error(cameraWho + ": needs a preset or fx, fy, u0, v0, width and height");
    }
    if (!(intrinsics_.fx > 0 && intrinsics_.fy > 0)) throw Error(cameraWho + ": fx and fy must be positive");
    if (jsonField(json, "depth_unit_mm", 1.0) != 1.0) {
      throw Error(manifest + ": only depth in whole millimetres (depth_unit_mm 1) is supported");
    }
    int joints = 0;
    if (json.contains("joint_layout")) {
      layout_ = jsonField<std::string>(json, "joint_layout");
      try {
        joints = JointLayout::byName(layout_).jointCount();
      } catch (const Error& e) {
        throw Error(manifest + ": " + e.what());
      }
    }
    const Json& frames = json.at("frames");
    if (!frames.is_array()) throw Error(manifest + ": frames must be an array");
    if (frames.empty()) throw Error(manifest + ": holds no frames");
    for (size_t i = 0; i < frames.size(); ++i) {
      const std::string who = manifest + ": frame " + std::to_string(i);
      checkKeys(frames[i], {"depth", "joints_xyz_mm"}, who);
      Frame f;
      f.depthFile = jsonField<std::string>(frames[i], "depth");
      if (!FileSystem::isFile(FileSystem::join(directory_, f.depthFile))) {
        throw Error(who + ": depth file " + FileSystem::join(directory_, f.depthFile) + " is missing");
      }
      if (frames[i].contains("joints_xyz_mm")) {
        if (!joints) throw Error(who + ": has joints but the recording names no joint_layout");
        const Json& rows = frames[i].at("joints_xyz_mm");
        if (!rows.is_array() || static_cast<int>(rows.size()) != joints) {
          throw Error(who + ": " + std::to_string(rows.size()) + " joints, " + layout_ + " has " +
                      std::to_string(joints));
        }
        Eigen::MatrixX3d m(joints, 3);
        for (int j = 0; j < joints; ++j) {
          const Json& xyz = rows[j];
          if (!xyz.is_array() || xyz.size() != 3) throw Error(who + ": joint " + std::to_string(j) + " needs x, y, z");
          for (int c = 0; c < 3; ++c) m(j, c) = xyz[c].get<double>();
        }
        io::checkGroundTruth(m, who);
        f.joints = m;
      }
      frames_.push_back(std::move(f));
    }
  });
}

DepthFrame HandViewRecording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  {
    std::lock_guard<std::mutex> lock(cacheMutex_);
    const auto it = cache_.find(index);
    if (it != cache_.end()) return it->second;
  }
  DepthFrame f = DepthImageFile::read(FileSystem::join(directory_, frames_[index].depthFile), intrinsics_);
  f.name = name_ + " frame " + std::to_string(index);
  if (frames_[index].joints) {
    f.groundTruthXyzMm = frames_[index].joints;
    f.layoutName = layout_;
  }
  std::lock_guard<std::mutex> lock(cacheMutex_);
  if (cache_.emplace(index, f).second) cacheOrder_.push_back(index);
  if (cacheOrder_.size() > kCachedFrames) {
    cache_.erase(cacheOrder_.front());
    cacheOrder_.pop_front();
  }
  return f;
}

void HandViewRecording::write(const std::string& directory, const std::string& name,
                              const std::vector<DepthFrame>& frames) {
  write(directory, name, static_cast<int>(frames.size()), [&](int i) { return frames[i]; });
}

void HandViewRecording::write(const std::string& directory, const std::string& name, int count,
                              const std::function<DepthFrame(int)>& frameAt, bool replace) {
  if (count <= 0) throw Error(directory + ": a recording needs at least one frame");
  if (!replace && FileSystem::exists(FileSystem::join(directory, kManifest))) {
    throw Error(directory + ": already holds a recording; write to a new folder (nothing was changed)");
  }
  FileSystem::makeDirectories(FileSystem::join(directory, "depth"));
  const DepthFrame first = frameAt(0);
  const CameraIntrinsics K = first.intrinsics;
  const bool withJoints = first.groundTruthXyzMm.has_value();
  Json json = {
      {"format", "handview-recording"},
      {"version", 1},
      {"name", name},
      {"camera", {{"fx", K.fx}, {"fy", K.fy}, {"u0", K.u0}, {"v0", K.v0}, {"width", K.width}, {"height", K.height}}},
      {"depth_unit_mm", 1}};
  if (withJoints) json["joint_layout"] = first.layoutName;
  Json& list = json["frames"] = Json::array();
  for (int i = 0; i < count; ++i) {
    const DepthFrame f = i == 0 ? first : frameAt(i);
    if (f.width() != K.width || f.height() != K.height)
      throw Error(directory + ": frame " + std::to_string(i) + " has another image size");
    if (f.groundTruthXyzMm.has_value() != withJoints)
      throw Error(directory + ": ground truth must be given for all frames or none");
    char file[32];
    std::snprintf(file, sizeof file, "depth/%06d.png", i);
    DepthImageFile::write(FileSystem::join(directory, file), f);
    Json entry = {{"depth", std::string(file)}};
    if (withJoints) {
      Json& joints = entry["joints_xyz_mm"] = Json::array();
      const auto& r = *f.groundTruthXyzMm;
      for (Eigen::Index j = 0; j < r.rows(); ++j) joints.push_back({r(j, 0), r(j, 1), r(j, 2)});
    }
    list.push_back(std::move(entry));
  }
  AtomicFile::writeText(FileSystem::join(directory, kManifest), json.dump(1) + "\n");
}

}  // namespace hv
