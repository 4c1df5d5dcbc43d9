// Helpers shared by the core tests: the golden fixtures of shared/data/golden and synthetic depth scenes.
#pragma once

#include "hv/CameraIntrinsics.h"
#include "hv/DepthFrame.h"

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace hv::test {

// A fresh folder under the system's temporary directory, removed again when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// HV_GOLDEN_DIR overrides the location (the GPU machine gets a copy inside the working tree).
inline std::string goldenDir() {
  if (const char* dir = std::getenv("HV_GOLDEN_DIR")) return dir;
  return std::string(HV_SHARED_DIR) + "/data/golden";
}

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
inline std::vector<double> jsonNumbers(const std::string& json, const std::string& key, int count) {
  const size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos) throw std::runtime_error("key " + key + " not in fixture");
  std::vector<double> out;
  // A JSON number value follows ':', '[', ',' or white space (never a letter, as the 0 of "u0" does).
  std::regex number(R"([\s\[:,](-?\d+(\.\d+)?([eE][-+]?\d+)?))");
  for (auto it = std::sregex_iterator(json.begin() + at + key.size() + 1, json.end(), number);
       it != std::sregex_iterator() && static_cast<int>(out.size()) < count; ++it) {
    out.push_back(std::stod((*it)[1].str()));
  }
  return out;
}

// A frame whose only surface is the camera-facing half of an ellipsoid (a hand-sized blob) plus optional
// clutter; depth is ray cast exactly, so the blob's centre is known.
struct BlobScene {
  Eigen::Vector3d centreMm{0, 0, 500};
  Eigen::Vector3d radiiMm{45, 50, 15};
  bool table = false;      // a horizontal plane y = tableY below the blob, from tableNear to 1200 mm deep
  double tableYMm = 120;
  double tableNearMm = 300;
  bool wall = false;       // a plane z = wallZ behind everything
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
