// A 3D point from rays through it: how an annotator places a joint by clicking it in two virtual views.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hv {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit length
};

class RayTriangulation {
 public:
  // The point with the least summed squared distance to the rays (the midpoint of the common
  // perpendicular for two). Throws hv::Error with fewer than two rays or when they are (nearly)
  // parallel: the clicks then say nothing about depth.
  static Eigen::Vector3d closestPoint(const std::vector<Ray>& rays);
  static double distance(const Ray& ray, const Eigen::Vector3d& point);
};

}  // namespace hv
