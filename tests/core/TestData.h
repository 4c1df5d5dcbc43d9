// Helpers shared by the core tests: the test data of tests/data (see its README.md) and synthetic depth scenes.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/FileSystem.h"

#include <unistd.h>
#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hv::test {

// A fresh folder under the system's temporary directory, removed again when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = FileSystem::join(FileSystem::temporaryDirectory(),
                             tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    FileSystem::makeDirectories(path_);
  }
  ~TempDir() { FileSystem::removeAll(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return FileSystem::join(path_, name); }

 private:
  std::string path_;
};

// A file or folder of tests/data, e.g. dataPath("eval/icvl_test_groundtruth_label.txt").
inline std::string dataPath(const std::string& relative) { return std::string(HV_TEST_DATA_DIR) + "/" + relative; }

// The outputs of the official implementation that the port must reproduce (tests/data/golden).
inline std::string goldenDir() { return dataPath("golden"); }

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename T>
std::vector<T> readRaw(const std::string& path) {
  const std::string bytes = readText(path);
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

// The first `count` numbers that follow "key" in a JSON text (enough for the fixtures' flat arrays).
// A JSON number value follows ':', '[', ',' or white space (never a letter, as the 0 of "u0" does).
inline std::vector<double> jsonNumbers(const std::string& json, const std::string& key, int count) {
  size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos) throw std::runtime_error("key " + key + " not in fixture");
  std::vector<double> out;
  for (at += key.size() + 2; at < json.size() && static_cast<int>(out.size()) < count; ++at) {
    const char c = json[at], before = json[at - 1];
    const bool starts = (c == '-' || (c >= '0' && c <= '9')) &&
                        (before == ':' || before == '[' || before == ',' || before == ' ' || before == '\n');
    if (!starts) continue;
    char* end = nullptr;
    out.push_back(std::strtod(json.c_str() + at, &end));
    at = static_cast<size_t>(end - json.c_str()) - 1;
  }
  return out;
}

// Copies the first `bytes` bytes of a file (a truncated file for the bad-input tests).
inline void writeTruncatedCopy(const std::string& from, const std::string& to, std::uint64_t bytes) {
  const std::string all = readText(from);
  std::ofstream(to, std::ios::binary) << all.substr(0, bytes);
}

// A frame whose only surface is the camera-facing half of an ellipsoid (a hand-sized blob) plus optional
// clutter; depth is ray cast exactly, so the blob's centre is known.
struct BlobScene {
  Eigen::Vector3d centreMm{0, 0, 500};
  Eigen::Vector3d radiiMm{45, 50, 15};
  bool table = false;  // a horizontal plane y = tableY below the blob, from tableNear to 1200 mm deep
  double tableYMm = 120;
  double tableNearMm = 300;
  bool wall = false;  // a plane z = wallZ behind everything
  double wallZMm = 900;
};

inline DepthFrame renderBlobScene(const BlobScene& scene, const CameraIntrinsics& K) {
  DepthFrame frame;
  frame.name = "synthetic blob scene";
  frame.intrinsics = K;
  frame.depthMm.assign(static_cast<size_t>(K.width) * K.height, 0.0f);
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray((u - K.u0) / K.fx, (v - K.v0) / K.fy, 1.0);  // point at depth t is t * ray
      double best = 1e18;
      // Ellipsoid: |(t*ray - c) / r|^2 = 1.
      const Eigen::Vector3d a = ray.cwiseQuotient(scene.radiiMm), b = scene.centreMm.cwiseQuotient(scene.radiiMm);
      const double qa = a.squaredNorm(), qb = -2 * a.dot(b), qc = b.squaredNorm() - 1;
      const double disc = qb * qb - 4 * qa * qc;
      if (disc >= 0) best = std::min(best, (-qb - std::sqrt(disc)) / (2 * qa));
      if (scene.table && ray.y() > 1e-9) {
        const double t = scene.tableYMm / ray.y();
        if (t >= scene.tableNearMm && t <= 1200) best = std::min(best, t);
      }
      if (scene.wall) best = std::min(best, scene.wallZMm);
      if (best < 1e17) frame.depthMm[static_cast<size_t>(v) * K.width + u] = static_cast<float>(std::round(best));
    }
  }
  return frame;
}

}  // namespace hv::test
