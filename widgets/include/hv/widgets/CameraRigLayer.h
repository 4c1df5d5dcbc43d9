// The virtual cameras of the rig drawn as small frustums on their sphere around the hand centre.
#pragma once

#include "hv/core/VirtualCameraRig.h"

#include <Eigen/Core>
#include <array>
#include <vector>
#include <vtkNew.h>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace hv {

class CameraRigLayer {
 public:
  CameraRigLayer();
  ~CameraRigLayer();

  void addTo(vtkRenderer* renderer);
  // One frustum per view, apex at the virtual camera's centre, looking at the hand centre, coloured by `rgb`
  // (one colour per view; missing colours are grey).
  void setRig(const VirtualCameraRig& rig, const Eigen::Vector3d& centreXyzMm,
              const std::vector<std::array<unsigned char, 3>>& rgb, double sizeMm = 30);
  void setVisible(bool visible);
  // Where view `view`'s camera sits in the original camera frame (mm).
  static Eigen::Vector3d cameraCentre(const VirtualCameraRig& rig, int view, const Eigen::Vector3d& centreXyzMm);
  vtkActor* actor() const;

 private:
  vtkNew<vtkPolyData> frustums_;
  vtkNew<vtkActor> actor_;
};

}  // namespace hv
