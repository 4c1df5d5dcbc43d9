// Least squares over rays: sum_i |(I - d_i d_i^T)(p - o_i)|^2 is minimal where
// sum_i (I - d_i d_i^T) p = sum_i (I - d_i d_i^T) o_i.
#include "hv/core/RayTriangulation.h"

#include "hv/core/Error.h"

#include <Eigen/Dense>
#include <cmath>

namespace hv {

Eigen::Vector3d RayTriangulation::closestPoint(const std::vector<Ray>& rays) {
  if (rays.size() < 2) throw Error("triangulation needs at least two rays, got " + std::to_string(rays.size()));
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Ray& ray : rays) {
    const Eigen::Vector3d d = ray.direction.normalized();
    const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - d * d.transpose();
    a += p;
    b += p * ray.origin;
  }
  // Parallel rays leave `a` rank 2; under ~1 degree between them depth is too uncertain to be useful.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  if (eigen.eigenvalues()(0) < 1e-4 * static_cast<double>(rays.size())) {
    throw Error("the rays are almost parallel: pick the joint in two views that look at it from different sides");
  }
  return a.ldlt().solve(b);
}

double RayTriangulation::distance(const Ray& ray, const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = ray.direction.normalized(), r = point - ray.origin;
  return (r - d * d.dot(r)).norm();
}

}  // namespace hv
