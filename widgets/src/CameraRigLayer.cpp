// Frustum glyphs for the virtual cameras, the sphere cap through their centres and their rays to the hand.
#include "hv/widgets/CameraRigLayer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hv {

namespace {
void useCellColours(vtkActor* actor, vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();  // the colours carry meaning (confidence): keep them exact
}

// A point on the great circle from `a` to `b` around `centre` (both at the same distance from it).
Eigen::Vector3d slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& centre, double t) {
  const Eigen::Vector3d u = a - centre, v = b - centre;
  const double radius = u.norm();
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(u, v);
  return centre + radius * (Eigen::Quaterniond::Identity().slerp(t, q) * u.normalized());
}
}  // namespace

CameraRigLayer::CameraRigLayer() {
  useCellColours(actor_, frustums_);
  useCellColours(outlineActor_, outlines_);
  useCellColours(rayActor_, rays_);
  vtkNew<vtkPolyDataMapper> emphasisMapper;
  emphasisMapper->SetInputData(emphasis_);
  emphasisMapper->ScalarVisibilityOff();
  emphasisActor_->SetMapper(emphasisMapper);
  emphasisActor_->GetProperty()->LightingOff();
  emphasisActor_->GetProperty()->SetColor(1, 1, 1);
  vtkNew<vtkPolyDataMapper> gridMapper;
  gridMapper->SetInputData(grid_);
  gridMapper->ScalarVisibilityOff();
  gridActor_->SetMapper(gridMapper);
  gridActor_->GetProperty()->LightingOff();
  // Faint, but opaque: the colour of a 70 % grey-blue over the studio's background. Any translucent actor
  // sends every frame through VTK's order-independent translucency passes, a few more full-window
  // passes that software OpenGL pays for in every frame.
  gridActor_->GetProperty()->SetColor(0.33, 0.37, 0.43);
  setPixelScale(1);
}

CameraRigLayer::~CameraRigLayer() = default;

void CameraRigLayer::addTo(vtkRenderer* renderer) {
  for (vtkActor* a : {gridActor_.Get(), rayActor_.Get(), actor_.Get(), outlineActor_.Get(), emphasisActor_.Get()})
    renderer->AddActor(a);
}

void CameraRigLayer::setVisible(bool visible) {
  visible_ = visible;
  for (vtkActor* a : {actor_.Get(), outlineActor_.Get(), emphasisActor_.Get()}) a->SetVisibility(visible);
  gridActor_->SetVisibility(visible && guides_);
  rayActor_->SetVisibility(visible && guides_);
}

void CameraRigLayer::setGuidesVisible(bool visible) {
  guides_ = visible;
  setVisible(visible_);
}

bool CameraRigLayer::guidesVisible() const { return gridActor_->GetVisibility() != 0; }

void CameraRigLayer::setPixelScale(double scale) {
  outlineActor_->GetProperty()->SetLineWidth(static_cast<float>(1.0 * scale));
  emphasisActor_->GetProperty()->SetLineWidth(static_cast<float>(2.5 * scale));
  gridActor_->GetProperty()->SetLineWidth(static_cast<float>(1.0 * scale));
  rayActor_->GetProperty()->SetLineWidth(static_cast<float>(1.0 * scale));
}

vtkActor* CameraRigLayer::actor() const { return actor_; }

Eigen::Vector3d CameraRigLayer::cameraCentre(const VirtualCameraRig& rig, int view, const Eigen::Vector3d& c) {
  // The virtual camera's origin maps back through p = R^T (p_v - c) + c with p_v = 0.
  return c - rig.rotation(view).transpose() * c;
}

double CameraRigLayer::glyphSizeMm(const Eigen::Vector3d& centreXyzMm) { return 0.09 * centreXyzMm.norm(); }

std::array<Eigen::Vector3d, 4> CameraRigLayer::frustumCorners(const VirtualCameraRig& rig, int view,
                                                              const Eigen::Vector3d& centreXyzMm, double sizeMm) {
  const Eigen::Matrix3d toOriginal = rig.rotation(view).transpose();  // virtual camera axes in the original frame
  const Eigen::Vector3d apex = cameraCentre(rig, view, centreXyzMm);
  std::array<Eigen::Vector3d, 4> corners;
  int k = 0;
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    corners[k++] = apex + sizeMm * (toOriginal.col(2) + 0.6 * sx * toOriginal.col(0) + 0.45 * sy * toOriginal.col(1));
  return corners;
}

void CameraRigLayer::setRig(const VirtualCameraRig& rig, const Eigen::Vector3d& c,
                            const std::vector<std::array<unsigned char, 3>>& rgb, double sizeMm,
                            const std::vector<bool>& emphasised, int omitted) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> faces, edges, emphasisEdges;
  vtkNew<vtkUnsignedCharArray> faceColours, edgeColours;
  faceColours->SetNumberOfComponents(3);
  edgeColours->SetNumberOfComponents(3);
  for (int v = 0; v < rig.size(); ++v) {
    const Eigen::Vector3d apex = cameraCentre(rig, v, c);
    const vtkIdType base = points->GetNumberOfPoints();
    points->InsertNextPoint(apex.data());
    for (const Eigen::Vector3d& corner : frustumCorners(rig, v, c, sizeMm)) points->InsertNextPoint(corner.data());
    const std::array<unsigned char, 3> colour =
        v < static_cast<int>(rgb.size()) ? rgb[v] : std::array<unsigned char, 3>{150, 150, 150};
    // The outline a step lighter than the faces: the pyramid's shape reads even where its colour is dark.
    std::array<unsigned char, 3> edge{};
    for (int k = 0; k < 3; ++k) edge[k] = static_cast<unsigned char>(std::min(255, colour[k] + (255 - colour[k]) / 3));
    const bool strong = v < static_cast<int>(emphasised.size()) && emphasised[v];
    for (int k = 0; k < 4 && v != omitted; ++k) {
      const vtkIdType triangle[3] = {base, base + 1 + k, base + 1 + (k + 1) % 4};
      faces->InsertNextCell(3, triangle);
      faceColours->InsertNextTypedTuple(colour.data());
      const vtkIdType side[2] = {base, base + 1 + k}, rim[2] = {base + 1 + k, base + 1 + (k + 1) % 4};
      for (const vtkIdType* line : {side, rim}) {
        (strong ? emphasisEdges.Get() : edges.Get())->InsertNextCell(2, line);
        if (!strong) edgeColours->InsertNextTypedTuple(edge.data());
      }
    }
  }
  frustums_->SetPoints(points);
  frustums_->SetPolys(faces);
  frustums_->GetCellData()->SetScalars(faceColours);
  frustums_->Modified();
  outlines_->SetPoints(points);
  outlines_->SetLines(edges);
  outlines_->GetCellData()->SetScalars(edgeColours);
  outlines_->Modified();
  emphasis_->SetPoints(points);
  emphasis_->SetLines(emphasisEdges);
  emphasis_->Modified();

  // The rays: a selected camera's in its own colour, the others faint.
  vtkNew<vtkPoints> rayPoints;
  vtkNew<vtkCellArray> rayLines;
  vtkNew<vtkUnsignedCharArray> rayColours;
  rayColours->SetNumberOfComponents(3);
  const vtkIdType hand = rayPoints->InsertNextPoint(c.data());
  for (int v = 0; v < rig.size(); ++v) {
    const vtkIdType line[2] = {rayPoints->InsertNextPoint(cameraCentre(rig, v, c).data()), hand};
    rayLines->InsertNextCell(2, line);
    const bool strong = v < static_cast<int>(emphasised.size()) && emphasised[v];
    const std::array<unsigned char, 3> faint{70, 78, 92};
    rayColours->InsertNextTypedTuple(strong && v < static_cast<int>(rgb.size()) ? rgb[v].data() : faint.data());
  }
  rays_->SetPoints(rayPoints);
  rays_->SetLines(rayLines);
  rays_->GetCellData()->SetScalars(rayColours);
  rays_->Modified();

  // The cap: arcs on the sphere between neighbouring cameras of the 5x5 grid, along rows and columns.
  vtkNew<vtkPoints> gridPoints;
  vtkNew<vtkCellArray> gridLines;
  if (rig.size() == VirtualCameraRig::kGridViews) {
    constexpr int kSteps = 10;  // per arc: smooth at any size the studio shows
    auto polyline = [&](auto viewAt) {
      std::vector<vtkIdType> ids;
      for (int i = 0; i + 1 < 5; ++i) {
        const Eigen::Vector3d a = cameraCentre(rig, viewAt(i), c), b = cameraCentre(rig, viewAt(i + 1), c);
        for (int s = i == 0 ? 0 : 1; s <= kSteps; ++s)
          ids.push_back(gridPoints->InsertNextPoint(slerp(a, b, c, double(s) / kSteps).data()));
      }
      gridLines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    };
    for (int row = 0; row < 5; ++row) polyline([row](int i) { return 5 * row + i; });
    for (int column = 0; column < 5; ++column) polyline([column](int i) { return 5 * i + column; });
  }
  grid_->SetPoints(gridPoints);
  grid_->SetLines(gridLines);
  grid_->Modified();
}

}  // namespace hv
