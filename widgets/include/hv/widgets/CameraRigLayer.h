// The virtual cameras of the rig on their sphere around the hand centre: a frustum per camera, the cap
// of the sphere they sit on (a faint grid through the camera centres along the rig's rows and columns)
// and a thin ray from each camera to the hand centre, so that the rig reads as the sphere it is.
#pragma once

#include "hv/core/VirtualCameraRig.h"

#include <vtkNew.h>
#include <Eigen/Core>
#include <array>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace hv {

class CameraRigLayer {
 public:
  CameraRigLayer();
  ~CameraRigLayer();

  void addTo(vtkRenderer* renderer);
  // One frustum per view, apex at the virtual camera's centre, looking at the hand centre, `sizeMm` deep,
  // coloured by `rgb` (one colour per view; missing colours are grey). Views with `emphasised` set get a
  // white outline (the selected views). View `omitted` gets no frustum: the eye is looking through it.
  void setRig(const VirtualCameraRig& rig, const Eigen::Vector3d& centreXyzMm,
              const std::vector<std::array<unsigned char, 3>>& rgb, double sizeMm = 30,
              const std::vector<bool>& emphasised = {}, int omitted = -1);
  void setVisible(bool visible);
  // The cap grid and the rays (drawn with the frustums unless turned off).
  void setGuidesVisible(bool visible);
  bool guidesVisible() const;
  // Outline widths in device pixels.
  void setPixelScale(double scale);
  // Where view `view`'s camera sits in the original camera frame (mm).
  static Eigen::Vector3d cameraCentre(const VirtualCameraRig& rig, int view, const Eigen::Vector3d& centreXyzMm);
  // The frustum depth that reads at the studio's default size: a fraction of the sphere's radius.
  static double glyphSizeMm(const Eigen::Vector3d& centreXyzMm);
  // The four far corners of view `view`'s frustum glyph of `sizeMm`, as drawn (what a framing must contain).
  static std::array<Eigen::Vector3d, 4> frustumCorners(const VirtualCameraRig& rig, int view,
                                                       const Eigen::Vector3d& centreXyzMm, double sizeMm);
  vtkActor* actor() const;
  // The grid's lines, one polyline per rig row and column (for tests: what the guides consist of).
  const vtkPolyData* capGrid() const { return grid_; }
  const vtkPolyData* rays() const { return rays_; }

 private:
  vtkNew<vtkPolyData> frustums_, outlines_, emphasis_, grid_, rays_;
  vtkNew<vtkActor> actor_, outlineActor_, emphasisActor_, gridActor_, rayActor_;
  bool visible_ = true, guides_ = true;
};

}  // namespace hv
