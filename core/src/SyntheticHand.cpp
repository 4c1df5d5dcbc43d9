// Forward kinematics, a capsule surface blended by a smooth minimum, sphere-traced depth and a sensor model.
#include "hv/core/SyntheticHand.h"

#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"

#include <algorithm>
#include <cmath>

namespace hv {

namespace {

constexpr double kDeg = M_PI / 180.0;
// Per finger (index, middle, ring, little), adult sizes at a 190 mm hand (docs/synthetic-hand.md).
constexpr double kMetacarpal[4] = {68, 65, 58, 53};
constexpr double kProximal[4] = {40, 45, 42, 33};
constexpr double kMiddle[4] = {23, 27, 26, 19};
constexpr double kDistal[4] = {19, 20, 20, 18};
constexpr double kMcpOffsetX[4] = {24, 6, -12, -28};  // MCP heads on an arc across the palm (+x = thumb side)
constexpr double kSplayDeg[4] = {-5, 0, 4, 9};        // natural spread of the fingers
constexpr double kRadius[4][3] = {{9.5, 8.5, 7.5}, {10, 9, 8}, {9.5, 8.5, 7.5}, {8.5, 7.5, 7}};
constexpr double kThumbMetacarpal = 46, kThumbProximal = 32, kThumbDistal = 24;
const Eigen::Vector3d kThumbCmc(22, 12, 6);
const Eigen::Vector3d kPalmar(0, 0, 1);

Eigen::Matrix3d rotationZ(double deg) {
  return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Matrix3d rotationX(double deg) {
  return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

double capsuleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - r;
}

double smoothMin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

}  // namespace

const SyntheticHand::Limits& SyntheticHand::limits() {
  static const Limits l;
  return l;
}

double SyntheticHand::boneLengthMm(int bone) const {
  const int finger = bone / 4, segment = bone % 4;  // handView21 bones: 4 per finger, thumb first
  const double s = scale() * shape_.fingerScale[finger];
  if (finger == 0) {
    const double lengths[4] = {kThumbCmc.norm() * scale(), kThumbMetacarpal * s, kThumbProximal * s, kThumbDistal * s};
    return lengths[segment];
  }
  const int f = finger - 1;
  const double lengths[4] = {kMetacarpal[f] * scale(), kProximal[f] * s, kMiddle[f] * s, kDistal[f] * s};
  return lengths[segment];
}

Eigen::MatrixX3d SyntheticHand::joints(const HandPose& pose) const {
  Eigen::MatrixX3d hand(21, 3);  // hand frame: wrist at the origin, +y to the fingers, +z palmar
  hand.row(0).setZero();
  for (int f = 0; f < 4; ++f) {
    const double s = scale() * shape_.fingerScale[f + 1];
    const double x = kMcpOffsetX[f] * scale(), length = kMetacarpal[f] * scale();
    const Eigen::Vector3d mcp(x, std::sqrt(length * length - x * x), 0);
    const double abduct = (f < 2 ? -1 : 1) * pose.mcpAbduct[f] + kSplayDeg[f];
    const Eigen::Vector3d along = rotationZ(abduct) * Eigen::Vector3d::UnitY();
    auto direction = [&](double flexDeg) {
      return std::cos(flexDeg * kDeg) * along + std::sin(flexDeg * kDeg) * kPalmar;
    };
    const double f1 = pose.mcpFlex[f], f2 = f1 + pose.pipFlex[f], f3 = f2 + pose.dipFlex[f];
    const int base = 5 + 4 * f;
    hand.row(base) = mcp.transpose();
    hand.row(base + 1) = (mcp + kProximal[f] * s * direction(f1)).transpose();
    hand.row(base + 2) = hand.row(base + 1) + kMiddle[f] * s * direction(f2).transpose();
    hand.row(base + 3) = hand.row(base + 2) + kDistal[f] * s * direction(f3).transpose();
  }
  {
    const double s = scale() * shape_.fingerScale[0];
    const Eigen::Vector3d cmc = kThumbCmc * scale();
    const Eigen::Vector3d inPalm(std::sin(40 * kDeg), std::cos(40 * kDeg), 0);
    const Eigen::Vector3d abducted =
        std::cos(pose.thumbCmcAbduct * kDeg) * inPalm + std::sin(pose.thumbCmcAbduct * kDeg) * kPalmar;
    const Eigen::Vector3d metacarpal = rotationZ(pose.thumbCmcFlex) * abducted;  // flexion sweeps across the palm
    const Eigen::Vector3d perpendicular = (kPalmar - kPalmar.dot(metacarpal) * metacarpal).normalized();
    auto direction = [&](double flexDeg) {
      return std::cos(flexDeg * kDeg) * metacarpal + std::sin(flexDeg * kDeg) * perpendicular;
    };
    const Eigen::Vector3d mcp = cmc + kThumbMetacarpal * s * metacarpal;
    const Eigen::Vector3d ip = mcp + kThumbProximal * s * direction(pose.thumbMcpFlex);
    const Eigen::Vector3d tip = ip + kThumbDistal * s * direction(pose.thumbMcpFlex + pose.thumbIpFlex);
    hand.row(1) = cmc.transpose();
    hand.row(2) = mcp.transpose();
    hand.row(3) = ip.transpose();
    hand.row(4) = tip.transpose();
  }
  // The wrist bends the hand (not the forearm) about the wrist joint.
  const Eigen::Matrix3d wrist = rotationZ(pose.wristDeviation) * rotationX(pose.wristFlex);
  const Eigen::Matrix3d toCamera = pose.rotation.normalized().toRotationMatrix();
  Eigen::MatrixX3d bent = (wrist * hand.transpose()).transpose();
  const Eigen::RowVector3d palm = (bent.row(0) + bent.row(5) + bent.row(9) + bent.row(13) + bent.row(17)) / 5.0;
  Eigen::MatrixX3d out(21, 3);
  for (int j = 0; j < 21; ++j) out.row(j) = (toCamera * (bent.row(j) - palm).transpose() + pose.centreMm).transpose();
  return out;
}

std::vector<SyntheticHand::Capsule> SyntheticHand::capsules(const HandPose& pose, const Eigen::MatrixX3d& j) const {
  const double s = scale();
  auto at = [&](int i) { return Eigen::Vector3d(j.row(i).transpose()); };
  std::vector<Capsule> c;
  for (int f = 0; f < 4; ++f) {
    const int base = 5 + 4 * f;
    for (int k = 0; k < 3; ++k) c.push_back({at(base + k), at(base + k + 1), kRadius[f][k] * s});
    c.push_back({at(0), at(base), 12.5 * s});  // the palm between wrist and knuckles
  }
  for (int k = 0; k < 3; ++k) c.push_back({at(5 + 4 * k), at(9 + 4 * k), 11.5 * s});  // across the knuckles
  c.push_back({at(1), at(2), 11 * s});
  c.push_back({at(2), at(3), 10 * s});
  c.push_back({at(3), at(4), 9 * s});
  c.push_back({at(0), at(1), 12 * s});
  c.push_back({at(1), at(5), 9 * s});  // the web between thumb and index
  // The forearm leaves the wrist opposite the unbent hand's fingers.
  const Eigen::Matrix3d toCamera = pose.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d forearm = pose.forearmDirection.squaredNorm() > 1e-12
                                      ? Eigen::Vector3d(pose.forearmDirection.normalized())
                                      : Eigen::Vector3d(toCamera * Eigen::Vector3d(0, -1, 0));
  c.push_back({at(0), at(0) + pose.forearmLengthMm * s * forearm, 27 * s});
  return c;
}

namespace {
thread_local bool serialRows = false;
}
SyntheticHand::SerialScope::SerialScope() { serialRows = true; }
SyntheticHand::SerialScope::~SerialScope() { serialRows = false; }

DepthFrame SyntheticHand::render(const HandPose& pose, const CameraIntrinsics& K, const SensorModel& sensor,
                                 std::uint64_t noiseSeed, double tablePlaneY, double wallZ) const {
  const Eigen::MatrixX3d j = joints(pose);
  const std::vector<Capsule> parts = capsules(pose, j);
  const double blend = 6.0 * scale();
  // The distance to the capsules a ray can come near: `near` lists them (indices into parts). Capsules
  // whose bounding sphere (grown by the blend radius) the ray misses cannot change the surface it hits.
  auto sdf = [&](const Eigen::Vector3d& p, const int* near, int count) {
    double d = 1e9;
    for (int k = 0; k < count; ++k) {
      const Capsule& c = parts[static_cast<size_t>(near[k])];
      d = smoothMin(d, capsuleDistance(p, c.a, c.b, c.radius), blend);
    }
    return d;
  };
  struct Bound {
    Eigen::Vector3d centre;
    double radius;
  };
  std::vector<Bound> bounds;
  for (const Capsule& c : parts) bounds.push_back({(c.a + c.b) / 2, (c.a - c.b).norm() / 2 + c.radius + blend + 1});
  constexpr int kMaxParts = 64;
  DepthFrame frame;
  frame.intrinsics = K;
  frame.depthMm.assign(static_cast<size_t>(K.width) * K.height, 0.0f);
  frame.groundTruthXyzMm = j;
  frame.layoutName = JointLayout::handView21().name;
  frame.name = "synthetic hand";

  // Only rays through the projected bounds of the hand can hit it.
  double zFar = 0;
  int u0 = K.width, u1 = -1, v0 = K.height, v1 = -1;
  for (const Capsule& c : parts) {
    for (const Eigen::Vector3d& p : {c.a, c.b}) {
      zFar = std::max(zFar, p.z() + c.radius);
      if (p.z() <= 1) continue;
      const double pad = c.radius * K.fx / p.z() + 2;
      const Eigen::Vector3d uvd = K.xyzToUvd(p);
      u0 = std::min(u0, int(uvd.x() - pad)), u1 = std::max(u1, int(uvd.x() + pad));
      v0 = std::min(v0, int(uvd.y() - pad)), v1 = std::max(v1, int(uvd.y() + pad));
    }
  }
  u0 = std::max(0, u0), v0 = std::max(0, v0), u1 = std::min(K.width - 1, u1), v1 = std::min(K.height - 1, v1);
  const double cosGrazing = std::cos(sensor.grazingLimitDeg * kDeg);

#pragma omp parallel for schedule(dynamic, 4) if (!serialRows)
  for (int v = 0; v < K.height; ++v) {
    std::mt19937_64 rng(noiseSeed * 1000003u +
                        static_cast<std::uint64_t>(v));  // per row: same result on any thread count
    std::normal_distribution<double> gauss(0, 1);
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray = Eigen::Vector3d((u - K.u0) / K.fx, (v - K.v0) / K.fy, 1).normalized();
      double depth = 0;
      bool hand = false;
      Eigen::Vector3d hit = Eigen::Vector3d::Zero();
      int near[kMaxParts];
      int nearCount = 0;
      double tStart = 1e9, tEnd = 0;
      if (u >= u0 && u <= u1 && v >= v0 && v <= v1 && zFar > 10) {
        for (size_t k = 0; k < bounds.size() && nearCount < kMaxParts; ++k) {
          const double along = bounds[k].centre.dot(ray);
          const double off2 = bounds[k].centre.squaredNorm() - along * along;
          if (along <= 0 || off2 > bounds[k].radius * bounds[k].radius) continue;
          near[nearCount++] = static_cast<int>(k);
          tStart = std::min(tStart, along - bounds[k].radius);
          tEnd = std::max(tEnd, along + bounds[k].radius);
        }
      }
      if (nearCount > 0) {
        double t = std::max(10.0, tStart);
        for (int step = 0; step < 96 && t < tEnd; ++step) {
          const double d = sdf(t * ray, near, nearCount);
          if (d < 0.05) {
            hand = true;
            break;
          }
          t += std::max(d, 0.05);
        }
        if (hand) {
          hit = t * ray;
          depth = hit.z();
        }
      }
      if (tablePlaneY > 0 && ray.y() > 1e-6) {
        const double z = (tablePlaneY / ray.y()) * ray.z();
        if (depth == 0 || z < depth) depth = z, hand = false;
      }
      if (wallZ > 0 && (depth == 0 || wallZ < depth)) depth = wallZ, hand = false;
      if (depth <= 0) continue;
      if (sensor.enabled) {
        if (hand) {
          const double h = 0.5;
          auto f = [&](const Eigen::Vector3d& p) { return sdf(p, near, nearCount); };
          const Eigen::Vector3d n =
              Eigen::Vector3d(f(hit + Eigen::Vector3d(h, 0, 0)) - f(hit - Eigen::Vector3d(h, 0, 0)),
                              f(hit + Eigen::Vector3d(0, h, 0)) - f(hit - Eigen::Vector3d(0, h, 0)),
                              f(hit + Eigen::Vector3d(0, 0, h)) - f(hit - Eigen::Vector3d(0, 0, h)))
                  .normalized();
          if (std::abs(n.dot(ray)) < cosGrazing) continue;  // grazing angle and silhouette: no return
        }
        depth += sensor.noiseAt500Mm * (depth / 500) * (depth / 500) * gauss(rng);
      }
      frame.depthMm[static_cast<size_t>(v) * K.width + u] = static_cast<float>(std::max(0.0, std::round(depth)));
    }
  }
  return frame;
}

HandShape SyntheticHand::sampleShape(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> length(165, 205), jitter(0.97, 1.03);
  HandShape shape;
  shape.handLengthMm = length(rng);
  for (double& s : shape.fingerScale) s = jitter(rng);
  return shape;
}

HandPose SyntheticHand::samplePose(std::mt19937_64& rng, const Eigen::Vector3d& centreMm) {
  const Limits& L = limits();
  std::uniform_real_distribution<double> unit(0, 1);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  std::normal_distribution<double> wobble(0, 6);
  HandPose p;
  p.centreMm = centreMm;
  const double kind = unit(rng);
  // Neighbouring fingers flex together: one base curl per hand, varied per finger.
  const double curl = kind < 0.2 ? 5 : kind < 0.35 ? 85 : uniform(0, 70);
  for (int f = 0; f < 4; ++f) {
    double mcp = curl + wobble(rng), pip = curl * 1.15 + wobble(rng);
    if (kind >= 0.35 && kind < 0.5 && f == 0) mcp = pip = uniform(0, 10);  // point: the index stays straight
    if (kind >= 0.5 && kind < 0.65 && f == 0) mcp = 45, pip = 35;          // pinch: index curls to the thumb
    if (kind >= 0.35 && kind < 0.5 && f > 0) mcp = 85 + wobble(rng), pip = 100 + wobble(rng);
    p.mcpFlex[f] = std::clamp(mcp, L.mcpFlexMin, L.mcpFlexMax);
    p.pipFlex[f] = std::clamp(pip, 0.0, L.pipMax);
    p.dipFlex[f] = std::clamp(p.pipFlex[f] * 2.0 / 3.0 + wobble(rng) * 0.5, L.dipMin, L.dipMax);  // DIP ~ 2/3 PIP
    p.mcpAbduct[f] =
        std::clamp(uniform(-0.5, 1.0) * L.abductMax[f] * (1 - curl / 120), -L.abductMax[f], L.abductMax[f]);
  }
  p.thumbCmcFlex = std::clamp(kind >= 0.5 && kind < 0.65 ? 40 : uniform(L.thumbCmcFlexMin, L.thumbCmcFlexMax),
                              L.thumbCmcFlexMin, L.thumbCmcFlexMax);
  p.thumbCmcAbduct = uniform(0, L.thumbCmcAbductMax);
  p.thumbMcpFlex = uniform(0, L.thumbMcpMax * (0.3 + 0.7 * curl / 90));
  p.thumbIpFlex = std::clamp(uniform(L.thumbIpMin, L.thumbIpMax) * (0.3 + 0.7 * curl / 90), L.thumbIpMin, L.thumbIpMax);
  p.wristFlex = uniform(-30, 30);
  p.wristDeviation = uniform(-10, 15);
  // Palm towards the camera, fingers up, then turned by up to +-70 degrees out of plane and +-90 in plane;
  // one hand in six shows its back.
  Eigen::Matrix3d facing;
  facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  Eigen::Quaterniond q(facing);
  if (unit(rng) < 1.0 / 6) q = q * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY());
  q = Eigen::AngleAxisd(uniform(-90, 90) * kDeg, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(uniform(-70, 70) * kDeg, Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(uniform(-70, 70) * kDeg, Eigen::Vector3d::UnitY()) * q;
  p.rotation = q.normalized();
  return p;
}

}  // namespace hv
