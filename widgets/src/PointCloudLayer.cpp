// Point cloud actor: vertices with per-point RGB, drawn unlit so that colours are exact on screen.
#include "hv/widgets/PointCloudLayer.h"

#include "hv/core/DepthColourMap.h"
#include "hv/core/DepthFrame.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <algorithm>
#include <cmath>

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
  xyz_ = xyz;
  rgb_ = rgb;
  rgb_.resize(xyz_.size(), {255, 255, 255});
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz_.size()));
  for (size_t i = 0; i < xyz_.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), xyz_[i].x(), xyz_[i].y(), xyz_[i].z());
  cloud_->SetPoints(points);
  applyEmphasis();
}

void PointCloudLayer::setEmphasisBox(const std::optional<std::array<double, 6>>& box, Outside outside,
                                     const std::array<unsigned char, 3>& background) {
  box_ = box;
  outside_ = outside;
  background_ = background;
  applyEmphasis();
}

void PointCloudLayer::applyEmphasis() {
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  colours->SetNumberOfTuples(static_cast<vtkIdType>(xyz_.size()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(xyz_.size()), static_cast<vtkIdType>(xyz_.size()));
  auto inside = [this](const Eigen::Vector3f& p) {
    const std::array<double, 6>& b = *box_;
    return p.x() >= b[0] && p.x() <= b[1] && p.y() >= b[2] && p.y() <= b[3] && p.z() >= b[4] && p.z() <= b[5];
  };
  for (size_t i = 0; i < xyz_.size(); ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    std::array<unsigned char, 3> c = rgb_[i];
    if (box_ && !inside(xyz_[i])) {
      if (outside_ == Outside::Hide) {
        colours->SetTypedTuple(id, c.data());
        continue;
      }
      // A quarter of the point's colour over the background: the surroundings stay legible as context.
      for (int k = 0; k < 3; ++k) c[k] = static_cast<unsigned char>((c[k] + 3 * background_[k]) / 4);
    }
    colours->SetTypedTuple(id, c.data());
    vertices->InsertNextCell(1, &id);
  }
  cloud_->SetVerts(vertices);
  cloud_->GetPointData()->SetScalars(colours);
  cloud_->Modified();
}

int PointCloudLayer::drawnPointCount() const { return static_cast<int>(cloud_->GetNumberOfVerts()); }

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
