// HandView recordings: a strict manifest and lazily read depth frames.
#include "hv/io/HandViewRecording.h"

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

void checkKeys(const JsonValue& object, const std::set<std::string>& known, const std::string& who) {
  for (const auto& [key, value] : object.asObject(who)) {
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
  const JsonValue json = JsonValue::parse(text.str(), manifest);
  checkKeys(json, {"format", "version", "name", "camera", "depth_unit_mm", "joint_layout", "frames"}, manifest);
  if (json.at("format", manifest).asString(manifest + ": format") != "handview-recording") {
    throw Error(manifest + ": not a HandView recording");
  }
  if (json.at("version", manifest).asInteger(manifest + ": version") != 1) throw Error(manifest + ": unsupported version");
  name_ = json.contains("name") ? json.at("name", manifest).asString(manifest + ": name") : FileSystem::fileName(directory);
  const JsonValue& camera = json.at("camera", manifest);
  const std::string cameraWho = manifest + ": camera";
  checkKeys(camera, {"preset", "fx", "fy", "u0", "v0", "width", "height"}, cameraWho);
  if (camera.contains("preset")) {
    try {
      intrinsics_ = CameraIntrinsics::preset(datasetFromName(camera.at("preset", cameraWho).asString(cameraWho)));
    } catch (const Error& e) {
      throw Error(cameraWho + ": " + e.what());
    }
  }
  auto number = [&](const char* key, double& out) {
    if (camera.contains(key)) out = camera.at(key, cameraWho).asNumber(cameraWho + "." + key);
  };
  number("fx", intrinsics_.fx);
  number("fy", intrinsics_.fy);
  number("u0", intrinsics_.u0);
  number("v0", intrinsics_.v0);
  if (camera.contains("width")) intrinsics_.width = int(camera.at("width", cameraWho).asInteger(cameraWho + ".width"));
  if (camera.contains("height")) intrinsics_.height = int(camera.at("height", cameraWho).asInteger(cameraWho + ".height"));
  if (!(intrinsics_.fx != 0 && intrinsics_.fy != 0 && intrinsics_.width > 0 && intrinsics_.height > 0)) {
    throw Error(cameraWho + ": needs a preset or fx, fy, u0, v0, width and height");
  }
  if (json.contains("depth_unit_mm") && json.at("depth_unit_mm", manifest).asNumber(manifest + ": depth_unit_mm") != 1.0) {
    throw Error(manifest + ": only depth in whole millimetres (depth_unit_mm 1) is supported");
  }
  int joints = 0;
  if (json.contains("joint_layout")) {
    layout_ = json.at("joint_layout", manifest).asString(manifest + ": joint_layout");
    try {
      joints = JointLayout::byName(layout_).jointCount();
    } catch (const Error& e) {
      throw Error(manifest + ": " + e.what());
    }
  }
  const auto& frames = json.at("frames", manifest).asArray(manifest + ": frames");
  if (frames.empty()) throw Error(manifest + ": holds no frames");
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string who = manifest + ": frame " + std::to_string(i);
    checkKeys(frames[i], {"depth", "joints_xyz_mm"}, who);
    Frame f;
    f.depthFile = frames[i].at("depth", who).asString(who + " depth");
    if (!FileSystem::isFile(FileSystem::join(directory, f.depthFile))) {
      throw Error(who + ": depth file " + FileSystem::join(directory, f.depthFile) + " is missing");
    }
    if (frames[i].contains("joints_xyz_mm")) {
      if (!joints) throw Error(who + ": has joints but the recording names no joint_layout");
      const auto& rows = frames[i].at("joints_xyz_mm", who).asArray(who + " joints_xyz_mm");
      if (static_cast<int>(rows.size()) != joints) {
        throw Error(who + ": " + std::to_string(rows.size()) + " joints, " + layout_ + " has " + std::to_string(joints));
      }
      Eigen::MatrixX3d m(joints, 3);
      for (int j = 0; j < joints; ++j) {
        const auto& xyz = rows[j].asArray(who + " joint " + std::to_string(j));
        if (xyz.size() != 3) throw Error(who + ": joint " + std::to_string(j) + " needs x, y, z");
        for (int c = 0; c < 3; ++c) m(j, c) = xyz[c].asNumber(who + " joint " + std::to_string(j));
      }
      f.joints = m;
    }
    frames_.push_back(std::move(f));
  }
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

void HandViewRecording::write(const std::string& directory, const std::string& name, const std::vector<DepthFrame>& frames) {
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
  JsonValue json;
  json["format"] = JsonValue("handview-recording");
  json["version"] = JsonValue(1);
  json["name"] = JsonValue(name);
  json["camera"]["fx"] = JsonValue(K.fx);
  json["camera"]["fy"] = JsonValue(K.fy);
  json["camera"]["u0"] = JsonValue(K.u0);
  json["camera"]["v0"] = JsonValue(K.v0);
  json["camera"]["width"] = JsonValue(K.width);
  json["camera"]["height"] = JsonValue(K.height);
  json["depth_unit_mm"] = JsonValue(1);
  if (withJoints) json["joint_layout"] = JsonValue(first.layoutName);
  JsonValue::Array list;
  for (int i = 0; i < count; ++i) {
    const DepthFrame f = i == 0 ? first : frameAt(i);
    if (f.width() != K.width || f.height() != K.height) throw Error(directory + ": frame " + std::to_string(i) + " has another image size");
    if (f.groundTruthXyzMm.has_value() != withJoints) throw Error(directory + ": ground truth must be given for all frames or none");
    char file[32];
    std::snprintf(file, sizeof file, "depth/%06d.png", i);
    DepthImageFile::write(FileSystem::join(directory, file), f);
    JsonValue entry;
    entry["depth"] = JsonValue(std::string(file));
    if (withJoints) {
      JsonValue::Array joints;
      for (Eigen::Index j = 0; j < f.groundTruthXyzMm->rows(); ++j) {
        const auto& r = *f.groundTruthXyzMm;
        joints.emplace_back(JsonValue::Array{JsonValue(r(j, 0)), JsonValue(r(j, 1)), JsonValue(r(j, 2))});
      }
      entry["joints_xyz_mm"] = JsonValue(std::move(joints));
    }
    list.push_back(std::move(entry));
  }
  json["frames"] = JsonValue(std::move(list));
  AtomicFile::writeText(FileSystem::join(directory, kManifest), json.dump(1) + "\n");
}

}  // namespace hv
