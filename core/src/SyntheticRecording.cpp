// Synthetic recordings: random-access frames so that any number of threads can generate them.
#include "hv/core/SyntheticRecording.h"

#include "hv/core/Error.h"

#include "SeedMix.h"

#include <random>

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
  return p;
}

}  // namespace

SyntheticRecording::SyntheticRecording(SyntheticRecordingOptions options)
    : options_(options), camera_(CameraIntrinsics::preset(options.camera)) {
  if (options_.frames < 1) throw Error("a synthetic recording needs at least one frame");
  if (options_.sequence) {
    std::mt19937_64 rng(options_.seed);
    sequenceShape_ = SyntheticHand::sampleShape(rng);
    for (int k = 0; k <= options_.frames / 30 + 1; ++k) keys_.push_back(SyntheticHand::samplePose(rng, randomCentre(rng)));
  }
}

std::string SyntheticRecording::name() const {
  return (options_.sequence ? "synthetic sequence, seed " : "synthetic poses, seed ") + std::to_string(options_.seed);
}

HandPose SyntheticRecording::pose(int index) const {
  if (index < 0 || index >= options_.frames) throw Error("synthetic frame " + std::to_string(index) + " out of range");
  if (options_.sequence) return blend(keys_[index / 30], keys_[index / 30 + 1], (index % 30) / 30.0);
  std::mt19937_64 rng(mixSeed(options_.seed, static_cast<std::uint64_t>(index)));
  const Eigen::Vector3d centre = randomCentre(rng);
  return SyntheticHand::samplePose(rng, centre);
}

DepthFrame SyntheticRecording::frame(int index) const {
  const HandPose p = pose(index);
  HandShape shape = sequenceShape_;
  if (!options_.sequence) {
    std::mt19937_64 rng(mixSeed(options_.seed ^ 0x5eedull, static_cast<std::uint64_t>(index)));
    shape = SyntheticHand::sampleShape(rng);
  }
  DepthFrame f = SyntheticHand(shape).render(p, camera_, options_.sensor,
                                             options_.seed * 100003u + static_cast<std::uint64_t>(index));
  f.name = "frame " + std::to_string(index) + " of " + name();
  return f;
}

}  // namespace hv
