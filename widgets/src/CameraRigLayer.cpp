// Frustum glyphs for the virtual cameras: a pyramid from each camera centre towards the hand.
#include "hv/widgets/CameraRigLayer.h"

#include <Eigen/Geometry>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace hv {

CameraRigLayer::CameraRigLayer() {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(frustums_);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();  // the colours carry meaning (confidence): keep them exact
  actor_->GetProperty()->SetLineWidth(2);
}

CameraRigLayer::~CameraRigLayer() = default;

void CameraRigLayer::addTo(vtkRenderer* renderer) { renderer->AddActor(actor_); }
void CameraRigLayer::setVisible(bool visible) { actor_->SetVisibility(visible); }
vtkActor* CameraRigLayer::actor() const { return actor_; }

Eigen::Vector3d CameraRigLayer::cameraCentre(const VirtualCameraRig& rig, int view, const Eigen::Vector3d& c) {
  // The virtual camera's origin maps back through p = R^T (p_v - c) + c with p_v = 0.
  return c - rig.rotation(view).transpose() * c;
}

void CameraRigLayer::setRig(const VirtualCameraRig& rig, const Eigen::Vector3d& c,
                            const std::vector<std::array<unsigned char, 3>>& rgb, double sizeMm) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> faces;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (int v = 0; v < rig.size(); ++v) {
    const Eigen::Matrix3d toOriginal = rig.rotation(v).transpose();  // virtual camera axes in the original frame
    const Eigen::Vector3d apex = cameraCentre(rig, v, c);
    const Eigen::Vector3d forward = toOriginal.col(2), right = toOriginal.col(0), down = toOriginal.col(1);
    const vtkIdType base = points->GetNumberOfPoints();
    points->InsertNextPoint(apex.data());
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Eigen::Vector3d corner = apex + sizeMm * (forward + 0.6 * sx * right + 0.45 * sy * down);
      points->InsertNextPoint(corner.data());
    }
    const std::array<unsigned char, 3> colour = v < static_cast<int>(rgb.size()) ? rgb[v] : std::array<unsigned char, 3>{150, 150, 150};
    for (int k = 0; k < 4; ++k) {
      const vtkIdType triangle[3] = {base, base + 1 + k, base + 1 + (k + 1) % 4};
      faces->InsertNextCell(3, triangle);
      colours->InsertNextTypedTuple(colour.data());
    }
  }
  frustums_->SetPoints(points);
  frustums_->SetPolys(faces);
  frustums_->GetCellData()->SetScalars(colours);
  frustums_->Modified();
}

}  // namespace hv
