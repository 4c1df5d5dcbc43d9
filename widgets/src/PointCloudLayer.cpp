// Point cloud actor: vertices with per-point RGB, drawn unlit so that colours are exact on screen.
#include "hv/widgets/PointCloudLayer.h"

#include "hv/core/DepthColourMap.h"
#include "hv/core/DepthFrame.h"

#include <algorithm>
#include <cmath>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace hv {

PointCloudLayer::PointCloudLayer() {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud_);
  mapper->SetColorModeToDirectScalars();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetPointSize(3);
}

PointCloudLayer::~PointCloudLayer() = default;

void PointCloudLayer::addTo(vtkRenderer* renderer) { renderer->AddActor(actor_); }

void PointCloudLayer::setPoints(const std::vector<Eigen::Vector3f>& xyz,
                                const std::vector<std::array<unsigned char, 3>>& rgb) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size()));
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  colours->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size()));
  vtkNew<vtkCellArray> vertices;
  for (size_t i = 0; i < xyz.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), xyz[i].x(), xyz[i].y(), xyz[i].z());
    const auto& c = i < rgb.size() ? rgb[i] : std::array<unsigned char, 3>{255, 255, 255};
    colours->SetTypedTuple(static_cast<vtkIdType>(i), c.data());
    const vtkIdType id = static_cast<vtkIdType>(i);
    vertices->InsertNextCell(1, &id);
  }
  cloud_->SetPoints(points);
  cloud_->SetVerts(vertices);
  cloud_->GetPointData()->SetScalars(colours);
  cloud_->Modified();
}

void PointCloudLayer::setDepthFrame(const DepthFrame& frame, float nearMm, float farMm) {
  std::vector<Eigen::Vector3f> xyz;
  std::vector<float> depth;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      const float d = frame.at(u, v);
      if (d < nearMm || d > farMm) continue;
      xyz.push_back(frame.intrinsics.uvdToXyz({double(u), double(v), double(d)}).cast<float>());
      depth.push_back(d);
    }
  }
  std::vector<std::array<unsigned char, 3>> rgb(xyz.size());
  if (!depth.empty()) {
    const auto [lo, hi] = std::minmax_element(depth.begin(), depth.end());
    const float range = std::max(1.0f, *hi - *lo);
    for (size_t i = 0; i < depth.size(); ++i) rgb[i] = depthColour((depth[i] - *lo) / range);
  }
  setPoints(xyz, rgb);
}

void PointCloudLayer::setPointSize(float pixels) { actor_->GetProperty()->SetPointSize(pixels); }
int PointCloudLayer::pointCount() const { return static_cast<int>(cloud_->GetNumberOfPoints()); }
vtkActor* PointCloudLayer::actor() const { return actor_; }

}  // namespace hv
