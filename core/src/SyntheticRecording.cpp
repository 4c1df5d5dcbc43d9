// Synthetic recordings: random-access frames so that any number of threads can generate them.
#include "hv/core/SyntheticRecording.h"

#include "hv/core/Error.h"

#include "SeedMix.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace hv {
namespace {

// Hand positions the sensors of the supported datasets see well: a hand 38-60 cm away, off centre.
Eigen::Vector3d randomCentre(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double x = unit(rng) * 160 - 80, y = unit(rng) * 100 - 50, z = 380 + unit(rng) * 220;
  return {x, y, z};
}

HandPose blend(const HandPose& a, const HandPose& b, double t) {
  const double s = t * t * (3 - 2 * t);  // ease in and out
  auto lerp = [s](double x, double y) { return x + s * (y - x); };
  HandPose p = a;
  for (int f = 0; f < 4; ++f) {
    p.mcpFlex[f] = lerp(a.mcpFlex[f], b.mcpFlex[f]);
    p.mcpAbduct[f] = lerp(a.mcpAbduct[f], b.mcpAbduct[f]);
    p.pipFlex[f] = lerp(a.pipFlex[f], b.pipFlex[f]);
    p.dipFlex[f] = lerp(a.dipFlex[f], b.dipFlex[f]);
  }
  p.thumbCmcFlex = lerp(a.thumbCmcFlex, b.thumbCmcFlex);
  p.thumbCmcAbduct = lerp(a.thumbCmcAbduct, b.thumbCmcAbduct);
  p.thumbMcpFlex = lerp(a.thumbMcpFlex, b.thumbMcpFlex);
  p.thumbIpFlex = lerp(a.thumbIpFlex, b.thumbIpFlex);
  p.wristFlex = lerp(a.wristFlex, b.wristFlex);
  p.wristDeviation = lerp(a.wristDeviation, b.wristDeviation);
  p.rotation = a.rotation.slerp(s, b.rotation);
  p.centreMm = a.centreMm + s * (b.centreMm - a.centreMm);
  const Eigen::Vector3d forearm = a.forearmDirection + s * (b.forearmDirection - a.forearmDirection);
  p.forearmDirection = forearm.squaredNorm() > 1e-6 ? Eigen::Vector3d(forearm.normalized()) : b.forearmDirection;
  return p;
}

Eigen::Vector3d unitVector(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0, 1);
  Eigen::Vector3d v(gauss(rng), gauss(rng), gauss(rng));
  return v.norm() > 1e-9 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitY();
}

// A hand centre that projects within 25 pixels of one of the image's four borders (either side of it).
Eigen::Vector3d borderCentre(std::mt19937_64& rng, const CameraIntrinsics& K) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double z = 380 + unit(rng) * 220;
  const int side = static_cast<int>(unit(rng) * 4) % 4;
  double u = unit(rng) * K.width, v = unit(rng) * K.height;
  const double off = unit(rng) * 50 - 25;
  if (side == 0) u = off;
  if (side == 1) u = K.width + off;
  if (side == 2) v = off;
  if (side == 3) v = K.height + off;
  return K.uvdToXyz({u, v, z});
}

// Rays with unit depth component: t along them is the depth.
Eigen::Vector3d pixelRay(const CameraIntrinsics& K, int u, int v) { return {(u - K.u0) / K.fx, (v - K.v0) / K.fy, 1}; }

// Depth of the nearest hit of ray on an ellipsoid (0: none).
double ellipsoidDepth(const Eigen::Vector3d& ray, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii) {
  const Eigen::Vector3d d = ray.cwiseQuotient(radii), c = centre.cwiseQuotient(radii);
  const double a = d.squaredNorm(), b = -2 * d.dot(c), cc = c.squaredNorm() - 1;
  const double disc = b * b - 4 * a * cc;
  if (disc < 0) return 0;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  return t > 0 ? t : 0;
}

// Depth of the nearest hit of ray on an axis-aligned box (0: none).
double boxDepth(const Eigen::Vector3d& ray, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t0 = 0, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(ray[k]) < 1e-12) {
      if (0 < lo[k] || 0 > hi[k]) return 0;
      continue;
    }
    double a = lo[k] / ray[k], b = hi[k] / ray[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  return t0 <= t1 && t0 > 0 ? t0 : 0;
}

// Everything around the hand that SceneClutter asks for, drawn from `rng` (the frame's or the sequence's).
struct Scene {
  bool torso = false, object = false, secondHand = false;
  Eigen::Vector3d torsoCentre, torsoRadii, objectLo, objectHi;
  HandShape otherShape;
  HandPose otherPose;
};

Scene sampleScene(const SceneClutter& clutter, std::mt19937_64& rng, const Eigen::Vector3d& handCentre) {
  std::uniform_real_distribution<double> unit(0, 1);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  Scene s;
  // Every draw happens whatever is switched on, so that one option never changes what another draws.
  s.torsoCentre = handCentre + Eigen::Vector3d(uniform(-120, 120), uniform(80, 260), uniform(260, 480));
  s.torsoRadii = Eigen::Vector3d(uniform(160, 210), uniform(280, 340), uniform(100, 140));
  const double objectSize = uniform(50, 100), objectSide = unit(rng) < 0.5 ? -1 : 1;
  const Eigen::Vector3d objectAt = handCentre + Eigen::Vector3d(objectSide * uniform(90, 150), 0, uniform(-40, 60));
  s.objectLo = objectAt - Eigen::Vector3d(objectSize / 2, objectSize * uniform(1, 2), objectSize / 2);
  s.objectHi = objectAt + Eigen::Vector3d(objectSize / 2, 0, objectSize / 2);
  s.otherShape = SyntheticHand::sampleShape(rng);
  const double otherSide = unit(rng) < 0.5 ? -1 : 1;
  const Eigen::Vector3d otherAt =
      handCentre + Eigen::Vector3d(otherSide * uniform(190, 280), uniform(-60, 60), uniform(-60, 120));
  s.otherPose = SyntheticHand::samplePose(rng, otherAt);
  s.torso = clutter.torso;
  s.object = clutter.table;
  s.secondHand = clutter.secondHand;
  return s;
}

void composite(DepthFrame& frame, const DepthFrame& other) {
  for (size_t i = 0; i < frame.depthMm.size(); ++i) {
    const float d = other.depthMm[i];
    if (d > 0 && (frame.depthMm[i] <= 0 || d < frame.depthMm[i])) frame.depthMm[i] = d;
  }
}

// The torso and the object, with the hand's sensor noise, over what is rendered already (nearest wins).
void addSurfaces(DepthFrame& frame, const Scene& scene, const SensorModel& sensor, std::uint64_t noiseSeed) {
  if (!scene.torso && !scene.object) return;
  const CameraIntrinsics& K = frame.intrinsics;
  for (int v = 0; v < K.height; ++v) {
    std::mt19937_64 rng(mixSeed(noiseSeed, static_cast<std::uint64_t>(v)));
    std::normal_distribution<double> gauss(0, 1);
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray = pixelRay(K, u, v);
      double depth = 0;
      if (scene.torso) depth = ellipsoidDepth(ray, scene.torsoCentre, scene.torsoRadii);
      if (scene.object) {
        const double d = boxDepth(ray, scene.objectLo, scene.objectHi);
        if (d > 0 && (depth == 0 || d < depth)) depth = d;
      }
      if (depth <= 0) continue;
      if (sensor.enabled) depth += sensor.noiseAt500Mm * (depth / 500) * (depth / 500) * gauss(rng);
      float& out = frame.depthMm[static_cast<size_t>(v) * K.width + u];
      const float d = static_cast<float>(std::round(depth));
      if (out <= 0 || d < out) out = d;
    }
  }
}

// Patches with no return: 4 to 10 ellipses of 4 to 25 pixels, half of them on the hand.
void punchHoles(DepthFrame& frame, std::mt19937_64& rng, const Eigen::Vector3d& handUvd) {
  std::uniform_real_distribution<double> unit(0, 1);
  const int w = frame.width(), h = frame.height();
  const int holes = 4 + static_cast<int>(unit(rng) * 7);
  for (int k = 0; k < holes; ++k) {
    const bool onHand = k % 2 == 0;
    const double cu = onHand ? handUvd.x() + (unit(rng) - 0.5) * 120 : unit(rng) * w;
    const double cv = onHand ? handUvd.y() + (unit(rng) - 0.5) * 120 : unit(rng) * h;
    const double ru = 4 + unit(rng) * 21, rv = 4 + unit(rng) * 21;
    for (int v = std::max(0, int(cv - rv)); v <= std::min(h - 1, int(cv + rv)); ++v) {
      for (int u = std::max(0, int(cu - ru)); u <= std::min(w - 1, int(cu + ru)); ++u) {
        const double x = (u - cu) / ru, y = (v - cv) / rv;
        if (x * x + y * y <= 1) frame.depthMm[static_cast<size_t>(v) * w + u] = 0;
      }
    }
  }
}

}  // namespace

SceneClutter SceneClutter::fromNames(const std::string& names) {
  SceneClutter c;
  if (names == "none" || names.empty()) return c;
  if (names == "all") return {true, true, true, true, true, true};
  std::stringstream list(names);
  for (std::string name; std::getline(list, name, ',');) {
    if (name == "forearm")
      c.forearm = true;
    else if (name == "torso")
      c.torso = true;
    else if (name == "table")
      c.table = true;
    else if (name == "second-hand")
      c.secondHand = true;
    else if (name == "border")
      c.border = true;
    else if (name == "holes")
      c.holes = true;
    else
      throw Error("unknown scene clutter '" + name +
                  "' (known: forearm, torso, table, second-hand, border, holes, all, none)");
  }
  return c;
}

std::string SceneClutter::names() const {
  if (!any()) return "none";
  if (forearm && torso && table && secondHand && border && holes) return "all";
  std::string out;
  const std::pair<bool, const char*> parts[] = {{forearm, "forearm"},        {torso, "torso"},   {table, "table"},
                                                {secondHand, "second-hand"}, {border, "border"}, {holes, "holes"}};
  for (const auto& [on, name] : parts) {
    if (on) out += (out.empty() ? "" : ",") + std::string(name);
  }
  return out;
}

SyntheticRecording::SyntheticRecording(SyntheticRecordingOptions options)
    : options_(options), camera_(CameraIntrinsics::preset(options.camera)) {
  if (options_.frames < 1) throw Error("a synthetic recording needs at least one frame");
  if (options_.sequence) {
    std::mt19937_64 rng(options_.seed);
    sequenceShape_ = SyntheticHand::sampleShape(rng);
    for (int k = 0; k <= options_.frames / 30 + 1; ++k)
      keys_.push_back(SyntheticHand::samplePose(rng, randomCentre(rng)));
    if (options_.clutter.forearm || options_.clutter.border || options_.clutter.table) {
      for (size_t k = 0; k < keys_.size(); ++k) {
        std::mt19937_64 keyRng(mixSeed(options_.seed ^ 0xf0a3ull, k));
        arrange(keys_[k], keyRng);
      }
    }
  }
}

// Clutter that changes the pose itself: the forearm's direction and length, the hand at the border or
// low enough to rest on a table.
void SyntheticRecording::arrange(HandPose& pose, std::mt19937_64& rng) const {
  const Eigen::Vector3d border = borderCentre(rng, camera_);
  const Eigen::Vector3d away = unitVector(rng);
  std::uniform_real_distribution<double> unit(0, 1);
  const double bend = unit(rng) * 2.5, length = 420 + unit(rng) * 120;
  const double below = 50 + unit(rng) * 90;
  if (options_.clutter.border) pose.centreMm = border;
  // A table seen from above: the hand on it is below the camera's axis.
  if (options_.clutter.table && pose.centreMm.y() < below) pose.centreMm.y() = below;
  if (options_.clutter.forearm) {
    // Anywhere from straight on to sideways or towards the camera: the hand's own axis plus up to 2.5x a
    // random direction.
    const Eigen::Vector3d straight = pose.rotation.normalized().toRotationMatrix() * Eigen::Vector3d(0, -1, 0);
    pose.forearmDirection = (straight + bend * away).normalized();
    pose.forearmLengthMm = length;
  }
}

std::string SyntheticRecording::name() const {
  return (options_.sequence ? "synthetic sequence, seed " : "synthetic poses, seed ") + std::to_string(options_.seed) +
         (options_.clutter.any() ? ", clutter " + options_.clutter.names() : std::string());
}

HandPose SyntheticRecording::pose(int index) const {
  if (index < 0 || index >= options_.frames) throw Error("synthetic frame " + std::to_string(index) + " out of range");
  if (options_.sequence) return blend(keys_[index / 30], keys_[index / 30 + 1], (index % 30) / 30.0);
  std::mt19937_64 rng(mixSeed(options_.seed, static_cast<std::uint64_t>(index)));
  const Eigen::Vector3d centre = randomCentre(rng);
  HandPose p = SyntheticHand::samplePose(rng, centre);
  if (options_.clutter.forearm || options_.clutter.border || options_.clutter.table) {
    std::mt19937_64 clutterRng(mixSeed(options_.seed ^ 0xf0a3ull, static_cast<std::uint64_t>(index)));
    arrange(p, clutterRng);
  }
  return p;
}

DepthFrame SyntheticRecording::frame(int index) const {
  const HandPose p = pose(index);
  HandShape shape = sequenceShape_;
  if (!options_.sequence) {
    std::mt19937_64 rng(mixSeed(options_.seed ^ 0x5eedull, static_cast<std::uint64_t>(index)));
    shape = SyntheticHand::sampleShape(rng);
  }
  const std::uint64_t noiseSeed = options_.seed * 100003u + static_cast<std::uint64_t>(index);
  const SceneClutter& clutter = options_.clutter;
  // The table top the hand rests on: a horizontal plane just under its lowest joint (y points down).
  double tableY = 0;
  const Eigen::MatrixX3d joints = SyntheticHand(shape).joints(p);
  if (clutter.table) tableY = joints.col(1).maxCoeff() + 10 * shape.handLengthMm / 190;
  DepthFrame f = SyntheticHand(shape).render(p, camera_, options_.sensor, noiseSeed, tableY);
  if (clutter.torso || clutter.table || clutter.secondHand || clutter.holes) {
    // A sequence keeps its body, object and second hand where the first key pose put them.
    std::mt19937_64 sceneRng(
        mixSeed(options_.seed ^ 0x5ce7eull, options_.sequence ? 0u : static_cast<std::uint64_t>(index)));
    Scene scene = sampleScene(clutter, sceneRng, options_.sequence ? keys_[0].centreMm : p.centreMm);
    if (scene.object && tableY > 0) {
      // The object stands on the table beside the hand.
      const double height = scene.objectHi.y() - scene.objectLo.y();
      scene.objectHi.y() = tableY, scene.objectLo.y() = tableY - height;
    }
    addSurfaces(f, scene, options_.sensor, noiseSeed ^ 0x7035011ull);
    if (scene.secondHand) {
      composite(
          f, SyntheticHand(scene.otherShape).render(scene.otherPose, camera_, options_.sensor, noiseSeed ^ 0x5ec0dull));
    }
    if (clutter.holes) {
      std::mt19937_64 holeRng(mixSeed(options_.seed ^ 0x401e5ull, static_cast<std::uint64_t>(index)));
      punchHoles(f, holeRng, camera_.xyzToUvd(p.centreMm));
    }
  }
  f.name = "frame " + std::to_string(index) + " of " + name();
  return f;
}

}  // namespace hv
