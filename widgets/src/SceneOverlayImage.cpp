// A textured quad in the overlay plane: the image as an RGBA texture, blended over the scene.
#include "hv/widgets/SceneOverlayImage.h"

#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedActor2D.h>
#include <vtkUnsignedCharArray.h>
#include <cstring>

namespace hv {

SceneOverlayImage::SceneOverlayImage() {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(4);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  for (const auto& [s, t] : {std::pair{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}}) {
    const float st[2] = {s, t};
    tcoords->InsertNextTypedTuple(st);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, ids);
  quad_->SetPoints(points);
  quad_->SetPolys(polys);
  quad_->GetPointData()->SetTCoords(tcoords);
  setQuad(0, 0);
  texture_->SetInputData(pixels_);
  texture_->InterpolateOff();  // drawn 1:1: text stays sharp
  texture_->RepeatOff();
  texture_->EdgeClampOn();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(quad_);
  actor_->SetMapper(mapper);
  actor_->SetTexture(texture_);
  actor_->VisibilityOff();
}

SceneOverlayImage::~SceneOverlayImage() = default;

void SceneOverlayImage::addTo(vtkRenderer* renderer) { renderer->AddActor2D(actor_); }

void SceneOverlayImage::setImage(const QImage& image) {
  const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
  size_ = rgba.size();
  pixels_->SetDimensions(std::max(1, rgba.width()), std::max(1, rgba.height()), 1);
  pixels_->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<unsigned char*>(pixels_->GetScalarPointer());
  // VTK's rows run bottom-up.
  for (int y = 0; y < rgba.height(); ++y)
    std::memcpy(out + size_t(y) * rgba.width() * 4, rgba.constScanLine(rgba.height() - 1 - y),
                size_t(rgba.width()) * 4);
  pixels_->Modified();
  setQuad(0, 0);
}

void SceneOverlayImage::setQuad(double x0, double y0) {
  vtkPoints* points = quad_->GetPoints();
  const double w = size_.width(), h = size_.height();
  points->SetPoint(0, x0, y0, 0);
  points->SetPoint(1, x0 + w, y0, 0);
  points->SetPoint(2, x0 + w, y0 + h, 0);
  points->SetPoint(3, x0, y0 + h, 0);
  points->Modified();
  quad_->Modified();
}

void SceneOverlayImage::setTopLeft(int x, int y, int viewportHeight) {
  actor_->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  actor_->GetPositionCoordinate()->SetValue(x, viewportHeight - y - size_.height());
  setQuad(0, 0);
}

void SceneOverlayImage::setAnchor(const Eigen::Vector3d& xyz, double liftPx) {
  actor_->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  actor_->GetPositionCoordinate()->SetValue(xyz.x(), xyz.y(), xyz.z());
  setQuad(-size_.width() / 2.0, liftPx);
}

void SceneOverlayImage::setVisible(bool visible) { actor_->SetVisibility(visible && !size_.isEmpty()); }
bool SceneOverlayImage::isVisible() const { return actor_->GetVisibility() != 0; }

}  // namespace hv
