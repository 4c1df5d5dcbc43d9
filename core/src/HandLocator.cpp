// Hand-centre localisation; the automatic algorithm is described in docs/hand-locator.md.
#include "hv/core/HandLocator.h"

#include "hv/core/Error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hv {
namespace {

// The pixels of one depth-continuous surface grown from a seed, with their visible area.
struct Surface {
  std::vector<int> pixels;
  double areaMm2 = 0;
};

std::string frameName(const DepthFrame& frame) { return frame.name.empty() ? std::string("depth frame") : frame.name; }

Eigen::Vector3d pixelXyz(const DepthFrame& frame, int index) {
  const int w = frame.width();
  return frame.intrinsics.uvdToXyz({double(index % w), double(index / w), double(frame.depthMm[index])});
}

// True (not projected) area of a surface: |dP/du x dP/dv| per pixel from neighbours on the same surface,
// so that a table seen at a grazing angle counts with its real size. `onSurface` marks the surface's pixels
// (and earlier surfaces); a pixel without four continuous neighbours counts its fronto-parallel footprint.
double surfaceAreaMm2(const DepthFrame& frame, const std::vector<int>& pixels,
                      const std::vector<unsigned char>& onSurface, double continuityMm) {
  const int w = frame.width(), h = frame.height();
  const CameraIntrinsics& K = frame.intrinsics;
  double area = 0;
  for (int i : pixels) {
    const int u = i % w, v = i / w;
    const double d = frame.depthMm[i];
    const double footprint = (d / K.fx) * (d / K.fy);
    const int l = u > 0 ? i - 1 : i, r = u + 1 < w ? i + 1 : i, t = v > 0 ? i - w : i, b = v + 1 < h ? i + w : i;
    bool neighbours = l != r && t != b;
    for (int n : {l, r, t, b})
      neighbours = neighbours && onSurface[n] && std::abs(frame.depthMm[n] - d) <= continuityMm;
    if (!neighbours) {
      area += footprint;
      continue;
    }
    const Eigen::Vector3d du = (pixelXyz(frame, r) - pixelXyz(frame, l)) / double((r - l));
    const Eigen::Vector3d dv = (pixelXyz(frame, b) - pixelXyz(frame, t)) / double((b - t) / w);
    area += std::min(du.cross(dv).norm(), 20 * footprint);  // 20x: surfaces seen at up to ~87 degrees
  }
  return area;
}

}  // namespace

Eigen::Vector3d HandLocator::fromGroundTruth(const DepthFrame& frame, const JointLayout& layout) {
  if (!frame.groundTruthXyzMm) throw Error(frameName(frame) + ": has no ground-truth joints to centre the crop on");
  return frame.intrinsics.xyzToUvd(layout.centreFromJoints(*frame.groundTruthXyzMm));
}

// Grows the surface through 4-neighbours whose depth differs by less than continuityMm, within a depth
// band of one cube behind the seed (so a forearm or a table does not pull the centre far away), then
// moves the centre to the mean of the surface points inside the cube around it until it settles.
Eigen::Vector3d HandLocator::refineFromSeed(const DepthFrame& frame, int seed, std::vector<unsigned char>& visited,
                                            int& surfacePixels, const Eigen::Vector3d* startXyz) const {
  const int w = frame.width(), h = frame.height();
  const CameraIntrinsics& K = frame.intrinsics;
  const double seedDepth = frame.depthMm[seed];
  const double bandNear = seedDepth - options_.cubeMm / 2, bandFar = seedDepth + options_.cubeMm;
  auto inBand = [&](float d) { return d >= options_.nearMm && d <= options_.farMm && d >= bandNear && d <= bandFar; };

  Surface surface;
  surface.pixels.push_back(seed);
  visited[seed] = 1;
  for (size_t next = 0; next < surface.pixels.size(); ++next) {
    const int i = surface.pixels[next];
    const int u = i % w, v = i / w;
    const float d = frame.depthMm[i];
    const int neighbours[4] = {u > 0 ? i - 1 : -1, u + 1 < w ? i + 1 : -1, v > 0 ? i - w : -1, v + 1 < h ? i + w : -1};
    for (int n : neighbours) {
      if (n < 0 || visited[n]) continue;
      const float dn = frame.depthMm[n];
      if (!inBand(dn) || std::abs(dn - d) > options_.continuityMm) continue;
      visited[n] = 1;
      surface.pixels.push_back(n);
    }
  }
  surfacePixels = static_cast<int>(surface.pixels.size());
  surface.areaMm2 = surfaceAreaMm2(frame, surface.pixels, visited, options_.continuityMm);
  const double maxAreaMm2 = options_.cubeMm * options_.cubeMm;  // a hand with its forearm stays well below
  if (surface.areaMm2 < options_.minHandAreaMm2 || surface.areaMm2 > maxAreaMm2) {
    surfacePixels = -surfacePixels;  // not hand-sized: the caller tries the next surface
    return {};
  }

  std::vector<Eigen::Vector3d> points;
  points.reserve(surface.pixels.size());
  for (int i : surface.pixels) points.push_back(pixelXyz(frame, i));
  // Mean shift with a palm-sized flat kernel, started at the seed (the nearest point, usually on the
  // fingers): it climbs to the densest hand-sized part of the surface, the palm, and is not pulled
  // along a forearm the way the mean of the whole surface is.
  Eigen::Vector3d centre = pixelXyz(frame, seed);
  const double radius = options_.palmRadiusMm;
  if (startXyz) {
    const bool near = std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& p) {
      return (p - *startXyz).squaredNorm() <= radius * radius;
    });
    if (near) centre = *startXyz;
  }
  for (int iteration = 0; iteration < options_.maxIterations; ++iteration) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (const auto& p : points) {
      if ((p - centre).squaredNorm() <= radius * radius) {
        sum += p;
        ++count;
      }
    }
    if (count == 0) break;
    const Eigen::Vector3d moved = sum / count;
    const double shift = (moved - centre).norm();
    centre = moved;
    if (shift < 0.1) break;
  }
  Eigen::Vector3d uvd = K.xyzToUvd(centre);
  uvd.z() += options_.surfaceToCentreMm;
  return uvd;
}

Eigen::Vector3d HandLocator::find(const DepthFrame& frame) const {
  if (frame.groundTruthXyzMm && !frame.layoutName.empty()) {
    return fromGroundTruth(frame, JointLayout::byName(frame.layoutName));
  }
  return locate(frame);
}

Eigen::Vector3d HandLocator::fromSeedPixel(const DepthFrame& frame, int u, int v) const {
  const int w = frame.width(), h = frame.height();
  if (u < 0 || v < 0 || u >= w || v >= h) {
    throw Error(frameName(frame) + ": seed pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                ") lies outside the " + std::to_string(w) + "x" + std::to_string(h) + " image");
  }
  // The clicked pixel may have no measurement: take the nearest measured one within 15 pixels.
  int seed = -1;
  for (int radius = 0; radius <= 15 && seed < 0; ++radius) {
    double best = 1e18;
    for (int y = std::max(0, v - radius); y <= std::min(h - 1, v + radius); ++y) {
      for (int x = std::max(0, u - radius); x <= std::min(w - 1, u + radius); ++x) {
        const float d = frame.at(x, y);
        const double dist = (x - u) * (x - u) + (y - v) * (y - v);
        if (d >= options_.nearMm && d <= options_.farMm && dist < best) {
          best = dist;
          seed = y * w + x;
        }
      }
    }
  }
  if (seed < 0) {
    throw Error(frameName(frame) + ": no depth measured near pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                ")");
  }
  std::vector<unsigned char> visited(frame.depthMm.size(), 0);
  int pixels = 0;
  const Eigen::Vector3d centre = refineFromSeed(frame, seed, visited, pixels);
  if (pixels <= 0) {
    throw Error(frameName(frame) + ": the surface at pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                ") is not hand-sized");
  }
  return centre;
}

// Measured pixels in the depth range that pass `keep`, nearest first (a counting sort by whole millimetres).
template <typename Keep>
std::vector<int> nearestFirst(const DepthFrame& frame, double nearMm, double farMm, Keep keep) {
  const int base = static_cast<int>(nearMm);
  std::vector<int> start(static_cast<int>(farMm) - base + 2, 0);
  std::vector<int> kept;
  for (size_t i = 0; i < frame.depthMm.size(); ++i) {
    const float d = frame.depthMm[i];
    if (d >= nearMm && d <= farMm && keep(static_cast<int>(i))) {
      kept.push_back(static_cast<int>(i));
      ++start[int(d) - base + 1];
    }
  }
  for (size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
  std::vector<int> order(kept.size());
  for (int i : kept) order[start[int(frame.depthMm[i]) - base]++] = i;
  return order;
}

Eigen::Vector3d HandLocator::locate(const DepthFrame& frame, const std::optional<Eigen::Vector3d>& previousUvd) const {
  const int w = frame.width();
  const CameraIntrinsics& K = frame.intrinsics;
  std::vector<unsigned char> visited(frame.depthMm.size(), 0);
  auto firstHandSurface = [&](const std::vector<int>& seeds, Eigen::Vector3d& centre) {
    for (int seed : seeds) {
      if (visited[seed]) continue;
      int pixels = 0;
      centre = refineFromSeed(frame, seed, visited, pixels);
      if (pixels > 0) return true;
    }
    return false;
  };

  Eigen::Vector3d centre;
  if (previousUvd && previousUvd->allFinite() && previousUvd->z() > 0) {
    // Follow the hand: seeds inside last frame's cube, nearest to last frame's centre first (not nearest
    // to the camera: a forearm or a body that comes nearer must not take the hand's place), and the climb
    // to the palm starts from that centre.
    const Eigen::Vector3d c = K.uvdToXyz(*previousUvd);
    const Eigen::Vector3d surface = K.uvdToXyz(*previousUvd - Eigen::Vector3d(0, 0, options_.surfaceToCentreMm));
    const double half = options_.cubeMm / 2;
    const double halfU = half * K.fx / c.z(), halfV = half * K.fy / c.z();
    std::vector<int> seeds = nearestFirst(
        frame, std::max(options_.nearMm, c.z() - half), std::min(options_.farMm, c.z() + half), [&](int i) {
          return std::abs(i % w - previousUvd->x()) <= halfU && std::abs(i / w - previousUvd->y()) <= halfV;
        });
    std::vector<std::pair<double, int>> byDistance;
    byDistance.reserve(seeds.size());
    for (int i : seeds) byDistance.emplace_back((pixelXyz(frame, i) - surface).squaredNorm(), i);
    std::sort(byDistance.begin(), byDistance.end());
    for (size_t k = 0; k < seeds.size(); ++k) seeds[k] = byDistance[k].second;
    for (int seed : seeds) {
      if (visited[seed]) continue;
      int pixels = 0;
      centre = refineFromSeed(frame, seed, visited, pixels, &surface);
      if (pixels > 0) return centre;
    }
    std::fill(visited.begin(), visited.end(), 0);
  }
  if (firstHandSurface(nearestFirst(frame, options_.nearMm, options_.farMm, [](int) { return true; }), centre)) {
    return centre;
  }
  throw Error(frameName(frame) + ": no hand found: no hand-sized surface between " +
              std::to_string(static_cast<int>(options_.nearMm)) + " and " +
              std::to_string(static_cast<int>(options_.farMm)) + " mm");
}

}  // namespace hv
