// The geometry of one cropped frame seen from the rig's cameras: render parameters and joint mappings (§1.5, §3).
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/HandCrop.h"
#include "hv/core/RayTriangulation.h"
#include "hv/core/ViewRenderParams.h"
#include "hv/core/VirtualCameraRig.h"

#include <Eigen/Core>

namespace hv {

class ViewGeometry {
 public:
  ViewGeometry(const HandCrop& crop, const CameraIntrinsics& intrinsics, const VirtualCameraRig& rig);

  int viewCount() const { return rig_.size(); }
  const VirtualCameraRig& rig() const { return rig_; }
  Eigen::Matrix4d viewMatrix(int view) const;

  // What the renderer needs for `view`: every virtual camera shares the original intrinsics and crop_trans.
  ViewRenderParams renderParams(int view) const;

  // A view's crop-space prediction (u, v in crop pixels, depth normalised as in §1.4) -> original camera xyz (mm).
  Eigen::Vector3d cropToOriginalXyz(int view, const Eigen::Vector3d& uvdCropNormalized) const;
  // Original camera xyz (mm) -> that view's crop pixels and normalised depth (the A2J training target).
  Eigen::Vector3d originalXyzToCrop(int view, const Eigen::Vector3d& xyzMm) const;
  // The ray (original camera, mm) of everything that `view` shows at crop pixel `uvCrop`.
  Ray viewRay(int view, const Eigen::Vector2d& uvCrop) const;

 private:
  double cropScale_, cropTx_, cropTy_;  // from the float32 crop_trans, as the official code uses it
  CameraIntrinsics intrinsics_;
  VirtualCameraRig rig_;
  Eigen::Vector3d centreXyzMm_;
  double centreDepthMm_, halfCubeZMm_;
};

}  // namespace hv
