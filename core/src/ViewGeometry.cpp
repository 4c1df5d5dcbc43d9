// Per-frame view geometry: render parameters and the joint mappings between crop views and the camera.
#include "hv/core/ViewGeometry.h"

namespace hv {

ViewGeometry::ViewGeometry(const HandCrop& crop, const CameraIntrinsics& intrinsics, const VirtualCameraRig& rig)
    : cropScale_(crop.cropTrans(0, 0)),
      cropTx_(crop.cropTrans(0, 2)),
      cropTy_(crop.cropTrans(1, 2)),
      intrinsics_(intrinsics),
      rig_(rig),
      centreXyzMm_(crop.centreXyzMm),
      centreDepthMm_(crop.centreUvd.z()),
      halfCubeZMm_(crop.cubeMm.z() / 2) {}

Eigen::Matrix4d ViewGeometry::viewMatrix(int view) const { return rig_.viewMatrix(view, centreXyzMm_); }

ViewRenderParams ViewGeometry::renderParams(int view) const {
  ViewRenderParams p{};
  const Eigen::Matrix3d r = rig_.rotation(view);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.rotation[3 * i + j] = r(i, j);
    p.centre[i] = centreXyzMm_[i];
  }
  p.fx = intrinsics_.fx;
  p.fy = intrinsics_.fy;
  p.u0 = intrinsics_.u0;
  p.v0 = intrinsics_.v0;
  p.cropScale = cropScale_;
  p.cropTx = cropTx_;
  p.cropTy = cropTy_;
  return p;
}

Eigen::Vector3d ViewGeometry::cropToOriginalXyz(int view, const Eigen::Vector3d& uvdCrop) const {
  const double u = (uvdCrop.x() - cropTx_) / cropScale_, v = (uvdCrop.y() - cropTy_) / cropScale_;
  const double z = uvdCrop.z() * halfCubeZMm_ + centreDepthMm_;
  const Eigen::Vector3d xyzVirtual = intrinsics_.uvdToXyz({u, v, z});
  return rig_.rotation(view).transpose() * (xyzVirtual - centreXyzMm_) + centreXyzMm_;
}

Eigen::Vector3d ViewGeometry::originalXyzToCrop(int view, const Eigen::Vector3d& xyzMm) const {
  const Eigen::Vector3d xyzVirtual = rig_.rotation(view) * (xyzMm - centreXyzMm_) + centreXyzMm_;
  const Eigen::Vector3d uvd = intrinsics_.xyzToUvd(xyzVirtual);
  return {cropScale_ * uvd.x() + cropTx_, cropScale_ * uvd.y() + cropTy_, (uvd.z() - centreDepthMm_) / halfCubeZMm_};
}

Ray ViewGeometry::viewRay(int view, const Eigen::Vector2d& uvCrop) const {
  // Two points at different depths along the pixel; the virtual camera is a pinhole, so they span its ray.
  const Eigen::Vector3d nearPoint = cropToOriginalXyz(view, {uvCrop.x(), uvCrop.y(), -1.0});
  const Eigen::Vector3d farPoint = cropToOriginalXyz(view, {uvCrop.x(), uvCrop.y(), 1.0});
  return {nearPoint, (farPoint - nearPoint).normalized()};
}

}  // namespace hv
