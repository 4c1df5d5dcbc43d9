// The official uniform_view_matrix grid (level 4), its subsets and seeded random views.
#include "hv/core/VirtualCameraRig.h"

#include "hv/core/Error.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace hv {

VirtualCameraRig VirtualCameraRig::grid25() {
  VirtualCameraRig rig;
  const double step = M_PI / 6;  // linspace(-pi/3, pi/3, 5)
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {  // n = 5*i + j: elevation-major, as meshgrid(elev, azim, 'ij')
      rig.elevationRad_.push_back(-M_PI / 3 + step * i);
      rig.azimuthRad_.push_back(-M_PI / 3 + step * j);
    }
  }
  rig.elevationRad_[kOriginalView] = 0;  // exactly, so that view 12 is the identity
  rig.azimuthRad_[kOriginalView] = 0;
  return rig;
}

VirtualCameraRig VirtualCameraRig::random(int count, std::uint64_t seed) {
  if (count < 1) throw Error("a random rig needs at least one view, got " + std::to_string(count));
  VirtualCameraRig rig;
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> angle(-M_PI / 3, M_PI / 3);
  for (int i = 0; i < count; ++i) {
    rig.elevationRad_.push_back(angle(engine));
    rig.azimuthRad_.push_back(angle(engine));
  }
  return rig;
}

std::vector<int> VirtualCameraRig::uniformSubset(int viewCount) {
  switch (viewCount) {
    case 1:
      return {12};
    case 3:
      return {10, 12, 14};
    case 9:
      return {0, 2, 4, 10, 12, 14, 20, 22, 24};
    case 15:
      return {0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 20, 21, 22, 23, 24};
    case 25: {
      std::vector<int> all(25);
      for (int i = 0; i < 25; ++i) all[i] = i;
      return all;
    }
    default:
      throw Error("there is no uniform subset of " + std::to_string(viewCount) + " views (use 1, 3, 9, 15 or 25)");
  }
}

Eigen::Matrix3d VirtualCameraRig::rotation(int view) const {
  const double e = elevationRad(view), a = azimuthRad(view);
  Eigen::Matrix3d rx, ry;
  rx << 1, 0, 0, 0, std::cos(e), -std::sin(e), 0, std::sin(e), std::cos(e);
  ry << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return ry * rx;
}

Eigen::Matrix4d VirtualCameraRig::viewMatrix(int view, const Eigen::Vector3d& c) const {
  const Eigen::Matrix3d r = rotation(view);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = c - r * c;
  return m;
}

Eigen::Matrix4d VirtualCameraRig::inverseViewMatrix(int view, const Eigen::Vector3d& c) const {
  const Eigen::Matrix3d rt = rotation(view).transpose();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rt;
  m.topRightCorner<3, 1>() = c - rt * c;
  return m;
}

}  // namespace hv
