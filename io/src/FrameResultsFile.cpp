// Writing, reading and merging per-frame results.
#include "hv/io/FrameResultsFile.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/UvdResultFile.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace hv {
namespace {

constexpr const char* kFormat = "handview-results";

Json joints(const Eigen::MatrixX3d& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

// Inside hv::readJson: a wrong type is nlohmann's type_error, which names the key.
Eigen::MatrixX3d readJoints(const Json& v, const std::string& what) {
  if (!v.is_array()) throw Error(what + " must be an array of joints");
  Eigen::MatrixX3d m(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) {
    const std::vector<double> r = v[i].get<std::vector<double>>();
    if (r.size() != 3) throw Error(what + ": joint " + std::to_string(i) + " must hold 3 numbers");
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(r[k])) throw Error(what + ": joint " + std::to_string(i) + " is not finite");
      m(static_cast<Eigen::Index>(i), k) = r[k];
    }
  }
  return m;
}

void checkKeys(const Json& v, const std::set<std::string>& known, const std::string& what) {
  if (!v.is_object()) throw Error(what + " must be a JSON object");
  for (const auto& [key, value] : v.items()) {
    if (!known.count(key)) throw Error(what + ": unknown field '" + key + "'");
  }
}

// Names and messages are free text: quoted, with inner quotes doubled (RFC 4180).
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

}  // namespace

void FrameResults::write(const std::string& path) const {
  const std::string ext = FileSystem::extension(path);
  if (ext == ".json") return writeJson(path, *this);
  if (ext == ".csv") return writeCsv(path, *this);
  if (ext == ".txt") return writeUvd(path, *this);
  throw Error(path + ": unknown result format '" + ext + "' (use .json, .csv or .txt for UVD text)");
}

void FrameResults::writeJson(const std::string& path, const FrameResults& r) {
  Json root = {{"format", kFormat},
               {"version", 1},
               {"recording", r.recording},
               {"model", r.model},
               {"joint_layout", r.jointLayout},
               {"camera", {r.camera.fx, r.camera.fy, r.camera.u0, r.camera.v0, r.camera.width, r.camera.height}},
               {"options", r.options.is_null() ? Json::object() : r.options}};
  if (!r.shard.empty()) root["shard"] = r.shard;
  Json& frames = root["frames"] = Json::array();
  for (const FrameResult& f : r.frames) {
    Json j = {{"frame", f.frame}, {"name", f.name}};
    if (!f.ok()) {
      j["error"] = f.error;
      frames.push_back(std::move(j));
      continue;
    }
    j["centre_uvd"] = {f.centreUvd.x(), f.centreUvd.y(), f.centreUvd.z()};
    j["views"] = f.views;
    j["weights"] = f.weights;
    j["xyz_mm"] = joints(f.xyzMm);
    j["uvd"] = joints([&] {
      Eigen::MatrixX3d uvd(f.xyzMm.rows(), 3);
      for (Eigen::Index i = 0; i < uvd.rows(); ++i)
        uvd.row(i) = r.camera.xyzToUvd(f.xyzMm.row(i).transpose()).transpose();
      return uvd;
    }());
    if (f.errorMm) j["error_mm"] = *f.errorMm;
    if (!f.teacherLogits.empty()) j["teacher_logits"] = f.teacherLogits;
    if (!f.studentLogits.empty()) j["student_logits"] = f.studentLogits;
    if (!f.uniformTeacherLogits.empty()) {
      Json& uniform = j["uniform_teacher_logits"] = Json::object();
      for (const auto& [n, logits] : f.uniformTeacherLogits) uniform[std::to_string(n)] = logits;
    }
    if (!f.viewXyzMm.empty()) {
      Json& perView = j["view_xyz_mm"] = Json::array();
      for (const Eigen::MatrixX3d& m : f.viewXyzMm) perView.push_back(joints(m));
    }
    frames.push_back(std::move(j));
  }
  AtomicFile::writeText(path, root.dump(1) + "\n");
}

void FrameResults::writeCsv(const std::string& path, const FrameResults& r) {
  std::ostringstream out;
  out << std::setprecision(9);
  Eigen::Index joints = 0;
  for (const FrameResult& f : r.frames) {
    if (f.ok()) joints = f.xyzMm.rows();
  }
  out << "frame,name,problem,error_mm,views,weights";
  for (Eigen::Index i = 0; i < joints; ++i) out << ",x" << i << ",y" << i << ",z" << i;
  out << "\n";
  for (const FrameResult& f : r.frames) {
    out << f.frame << "," << csvField(f.name) << "," << csvField(f.error) << ",";
    if (f.errorMm) out << *f.errorMm;
    out << ",";
    for (size_t k = 0; k < f.views.size(); ++k) out << (k ? ";" : "") << f.views[k];
    out << ",";
    for (size_t k = 0; k < f.weights.size(); ++k) out << (k ? ";" : "") << f.weights[k];
    for (Eigen::Index i = 0; i < joints; ++i) {
      for (int k = 0; k < 3; ++k) {
        out << ",";
        if (f.ok()) out << f.xyzMm(i, k);
      }
    }
    out << "\n";
  }
  AtomicFile::writeText(path, out.str());
}

void FrameResults::writeUvd(const std::string& path, const FrameResults& r) {
  std::vector<Eigen::MatrixX3d> uvd;
  for (const FrameResult& f : r.frames) {
    if (!f.ok())
      throw Error(path + ": frame " + std::to_string(f.frame) + " has no estimate (" + f.error +
                  "); UVD text needs one per frame");
    Eigen::MatrixX3d m(f.xyzMm.rows(), 3);
    for (Eigen::Index i = 0; i < m.rows(); ++i) m.row(i) = r.camera.xyzToUvd(f.xyzMm.row(i).transpose()).transpose();
    uvd.push_back(m);
  }
  UvdResultFile::write(path, uvd);
}

FrameResults FrameResults::readJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": missing or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  const Json root = parseJson(text.str(), path);
  const std::string& who = path;
  checkKeys(root, {"format", "version", "recording", "model", "joint_layout", "camera", "options", "shard", "frames"},
            who);
  FrameResults r;
  hv::readJson(who, [&] {
    if (jsonField<std::string>(root, "format") != kFormat) throw Error(who + ": not a HandView results file");
    if (jsonField<std::int64_t>(root, "version") != 1) throw Error(who + ": unsupported results version");
    r.recording = jsonField<std::string>(root, "recording");
    r.model = jsonField<std::string>(root, "model");
    r.jointLayout = jsonField<std::string>(root, "joint_layout");
    const std::vector<double> cam = jsonField<std::vector<double>>(root, "camera");
    if (cam.size() != 6) throw Error(who + ": camera must hold fx, fy, u0, v0, width, height");
    r.camera = {cam[0], cam[1], cam[2], cam[3], static_cast<int>(cam[4]), static_cast<int>(cam[5])};
    r.options = root.at("options");
    if (!r.options.is_object()) throw Error(who + ": options must be a JSON object");
    r.shard = jsonField(root, "shard", std::string());
    const Json& frames = root.at("frames");
    if (!frames.is_array()) throw Error(who + ": frames must be an array");
    for (const Json& j : frames) {
      FrameResult f;
      const std::string what = who + ": frame";
      checkKeys(j,
                {"frame", "name", "error", "centre_uvd", "views", "weights", "xyz_mm", "uvd", "error_mm",
                 "teacher_logits", "student_logits", "uniform_teacher_logits", "view_xyz_mm"},
                what);
      f.frame = static_cast<int>(jsonField<std::int64_t>(j, "frame"));
      const std::string at = who + ": frame " + std::to_string(f.frame);
      f.name = jsonField<std::string>(j, "name");
      if (j.contains("error")) {
        f.error = jsonField<std::string>(j, "error");
        r.frames.push_back(f);
        continue;
      }
      const std::vector<double> c = jsonField<std::vector<double>>(j, "centre_uvd");
      if (c.size() != 3) throw Error(at + ": centre_uvd must hold 3 numbers");
      f.centreUvd = {c[0], c[1], c[2]};
      for (const Json& v : jsonField<std::vector<Json>>(j, "views"))
        f.views.push_back(static_cast<int>(jsonInteger(v)));
      f.weights = jsonField<std::vector<double>>(j, "weights");
      if (f.weights.size() != f.views.size()) throw Error(at + ": views and weights differ in length");
      f.xyzMm = readJoints(j.at("xyz_mm"), at + ": xyz_mm");
      if (j.contains("error_mm")) f.errorMm = jsonField<double>(j, "error_mm");
      if (j.contains("teacher_logits")) f.teacherLogits = jsonField<std::vector<double>>(j, "teacher_logits");
      if (j.contains("student_logits")) f.studentLogits = jsonField<std::vector<double>>(j, "student_logits");
      if (j.contains("uniform_teacher_logits")) {
        const Json& uniform = j.at("uniform_teacher_logits");
        if (!uniform.is_object()) throw Error(at + ": uniform_teacher_logits must be a JSON object");
        for (const auto& [key, logits] : uniform.items()) {
          const int n = key == "1" ? 1 : key == "3" ? 3 : key == "9" ? 9 : key == "15" ? 15 : 0;
          if (n == 0)
            throw Error(at + ": uniform_teacher_logits: '" + key +
                        "' is not a uniform subset of fewer than 25 views "
                        "(1, 3, 9 or 15)");
          std::vector<double> values = jsonField<std::vector<double>>(uniform, key);
          if (values.size() != static_cast<size_t>(n))
            throw Error(at + ": uniform_teacher_logits: '" + key + "' must hold one logit per view of the subset (" +
                        key + "), not " + std::to_string(values.size()));
          f.uniformTeacherLogits[n] = std::move(values);
        }
      }
      if (j.contains("view_xyz_mm")) {
        const Json& perView = j.at("view_xyz_mm");
        if (!perView.is_array()) throw Error(at + ": view_xyz_mm must be an array");
        for (const Json& m : perView) f.viewXyzMm.push_back(readJoints(m, at + ": view_xyz_mm"));
      }
      r.frames.push_back(std::move(f));
    }
  });
  return r;
}

FrameResults FrameResults::merge(const std::vector<FrameResults>& shards, const std::vector<std::string>& names) {
  if (shards.empty()) throw Error("nothing to merge");
  FrameResults out = shards.front();
  out.shard.clear();
  out.frames.clear();
  // The parts must be every shard of one split: a lost job's part must not pass as a shorter result.
  std::map<int, std::string> parts;  // shard index -> its file
  int count = 0;
  for (size_t s = 0; s < shards.size(); ++s) {
    const FrameResults& r = shards[s];
    const std::string& who = names.at(s);
    if (r.recording != out.recording || r.model != out.model || r.jointLayout != out.jointLayout ||
        r.options.dump() != out.options.dump()) {
      throw Error(who + ": was made from another recording, model or options than " + names.front());
    }
    int i = -1, n = 0;
    char slash = 0;
    std::istringstream in(r.shard);
    if (r.shard.empty() || !(in >> i >> slash >> n) || slash != '/' || n < 1 || i < 0 || i >= n) {
      throw Error(who + ": not the output of analyze --shard i/n" +
                  (r.shard.empty() ? "" : " (shard '" + r.shard + "')"));
    }
    if (count != 0 && n != count)
      throw Error(who + ": shard " + r.shard + " is of another split than " + names.front());
    count = n;
    if (!parts.emplace(i, who).second) throw Error(who + ": shard " + r.shard + " is also " + parts[i]);
  }
  for (int i = 0; i < count; ++i) {
    if (!parts.count(i))
      throw Error("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing from the merge");
  }
  std::map<int, FrameResult> byFrame;
  for (size_t s = 0; s < shards.size(); ++s) {
    for (const FrameResult& f : shards[s].frames) {
      if (!byFrame.emplace(f.frame, f).second) {
        throw Error(names.at(s) + ": frame " + std::to_string(f.frame) + " is in two shards");
      }
    }
  }
  for (auto& [index, f] : byFrame) out.frames.push_back(std::move(f));
  return out;
}

double FrameResults::meanErrorMm() const {
  double sum = 0;
  int n = 0;
  for (const FrameResult& f : frames) {
    if (f.ok() && f.errorMm) sum += *f.errorMm, ++n;
  }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace hv
