// The virtual cameras around the hand centre: the official 5x5 grid, its uniform subsets and random views.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hv {

class VirtualCameraRig {
 public:
  static constexpr int kGridViews = 25;
  static constexpr int kOriginalView = 12;  // elevation 0, azimuth 0: the identity

  // The official level-4 grid: view n = 5*i + j with elevation e_i and azimuth a_j in {-60,-30,0,30,60} degrees.
  static VirtualCameraRig grid25();
  // `count` views with (elevation, azimuth) ~ U(-60, 60) degrees, reproducible from `seed`.
  static VirtualCameraRig random(int count, std::uint64_t seed);
  // Indices into the 25-grid of the official uniform subsets of 1, 3, 9, 15 and 25 views (method.md §2).
  static std::vector<int> uniformSubset(int viewCount);

  int size() const { return static_cast<int>(elevationRad_.size()); }
  double elevationRad(int view) const { return elevationRad_.at(view); }
  double azimuthRad(int view) const { return azimuthRad_.at(view); }

  // p_virtual = Ry(a) Rx(e) (p - c) + c.
  Eigen::Matrix3d rotation(int view) const;
  // The 4x4 view matrix T(c) Ry(a) Rx(e) T(-c), original camera -> virtual camera, column points (mm).
  Eigen::Matrix4d viewMatrix(int view, const Eigen::Vector3d& centreXyzMm) const;
  // Its inverse, used to bring per-view joints back to the original camera for fusion.
  Eigen::Matrix4d inverseViewMatrix(int view, const Eigen::Vector3d& centreXyzMm) const;

 private:
  std::vector<double> elevationRad_, azimuthRad_;
};

}  // namespace hv
