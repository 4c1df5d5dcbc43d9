// Point cloud actor: vertices with per-point RGB, drawn unlit so that colours are exact on screen.
#include "hv/widgets/PointCloudLayer.h"

#include "hv/core/DepthColourMap.h"
#include "hv/core/DepthFrame.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace hv {

PointCloudLayer::PointCloudLayer() {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud_);
  mapper->SetColorModeToDirectScalars();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetPointSize(3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  cloud_->SetPoints(points);
  colours_->SetNumberOfComponents(3);
  colours_->SetName("colour");
  cloud_->GetPointData()->SetScalars(colours_);
  cloud_->SetVerts(vertices_);
  beforeRender_->SetClientData(this);
  beforeRender_->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<const PointCloudLayer*>(self)->refresh(); });
}

PointCloudLayer::~PointCloudLayer() {
  for (auto& [renderer, tag] : observed_) {
    if (renderer) renderer->RemoveObserver(tag);
  }
}

void PointCloudLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(actor_);
  // Changes pile up between frames (a frame step sets the points, then the crop box): the cloud is
  // rebuilt once, when it is next drawn or its bounds are asked for (the clipping range).
  for (unsigned long event : {vtkCommand::StartEvent, vtkCommand::ComputeVisiblePropBoundsEvent})
    observed_.emplace_back(renderer, renderer->AddObserver(event, beforeRender_));
}

void PointCloudLayer::setPoints(const std::vector<Eigen::Vector3f>& xyz,
                                const std::vector<std::array<unsigned char, 3>>& rgb) {
  vtkPoints* points = cloud_->GetPoints();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size()));
  auto* out = static_cast<float*>(points->GetVoidPointer(0));
  for (size_t i = 0; i < xyz.size(); ++i) std::copy_n(xyz[i].data(), 3, out + 3 * i);
  points->Modified();
  rgb_ = rgb;
  rgb_.resize(xyz.size(), {255, 255, 255});
  stale_ = true;
}

void PointCloudLayer::setDepthFrame(const DepthFrame& frame, float nearMm, float farMm) {
  // One pass for the range of the depths kept, one to back-project and colour them straight into the
  // arrays VTK draws from: a frame step of a full-size frame touches each pixel twice, nothing more.
  const int width = frame.width(), height = frame.height();
  const float* depth = frame.depthMm.data();
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(std::max(0, height));
  size_t count = 0;
  float lo = farMm, hi = nearMm;
  for (size_t i = 0; i < pixels; ++i) {
    const float d = depth[i];
    if (d < nearMm || d > farMm) continue;
    ++count;
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  vtkPoints* points = cloud_->GetPoints();
  points->SetNumberOfPoints(static_cast<vtkIdType>(count));
  auto* out = static_cast<float*>(points->GetVoidPointer(0));
  rgb_.resize(count);
  const float range = std::max(1.0f, hi - lo);
  const double u0 = frame.intrinsics.u0, v0 = frame.intrinsics.v0, fx = frame.intrinsics.fx, fy = frame.intrinsics.fy;
  size_t n = 0;
  for (int v = 0; v < height; ++v) {
    const double y = (v - v0) / fy;
    const float* row = depth + static_cast<size_t>(v) * static_cast<size_t>(width);
    for (int u = 0; u < width; ++u) {
      const float d = row[u];
      if (d < nearMm || d > farMm) continue;
      out[3 * n] = static_cast<float>((u - u0) * d / fx);
      out[3 * n + 1] = static_cast<float>(y * d);
      out[3 * n + 2] = d;
      rgb_[n] = depthColour((d - lo) / range);
      ++n;
    }
  }
  points->Modified();
  stale_ = true;
}

void PointCloudLayer::setEmphasisBox(const std::optional<std::array<double, 6>>& box, Outside outside,
                                     const std::array<unsigned char, 3>& background) {
  if (box == box_ && outside == outside_ && background == background_) return;
  box_ = box;
  outside_ = outside;
  background_ = background;
  stale_ = true;
}

void PointCloudLayer::refresh() const {
  if (!stale_) return;
  stale_ = false;
  const vtkIdType n = cloud_->GetNumberOfPoints();
  const auto* xyz = static_cast<const float*>(cloud_->GetPoints()->GetVoidPointer(0));
  colours_->SetNumberOfTuples(n);
  unsigned char* colour = colours_->GetPointer(0);
  // Every point is a vertex unless the outside is hidden: the vertex list is only rebuilt when its
  // content changes.
  const bool hide = box_ && outside_ == Outside::Hide;
  std::vector<vtkIdType> kept;
  if (hide) kept.reserve(static_cast<size_t>(n));
  const std::array<double, 6> b = box_.value_or(std::array<double, 6>{});
  for (vtkIdType i = 0; i < n; ++i) {
    const float* p = xyz + 3 * i;
    std::array<unsigned char, 3> c = rgb_[static_cast<size_t>(i)];
    if (box_ && !(p[0] >= b[0] && p[0] <= b[1] && p[1] >= b[2] && p[1] <= b[3] && p[2] >= b[4] && p[2] <= b[5])) {
      // A quarter of the point's colour over the background: the surroundings stay legible as context.
      if (outside_ == Outside::Dim) {
        for (int k = 0; k < 3; ++k) c[k] = static_cast<unsigned char>((c[k] + 3 * background_[k]) / 4);
      }
    } else if (hide) {
      kept.push_back(i);
    }
    std::copy_n(c.data(), 3, colour + 3 * i);
  }
  colours_->Modified();
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  const vtkIdType cells = hide ? static_cast<vtkIdType>(kept.size()) : n;
  if (hide || vertexCount_ != cells || vertexAll_ != !hide) {
    offsets->SetNumberOfValues(cells + 1);
    std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + cells + 1, vtkIdType{0});
    connectivity->SetNumberOfValues(cells);
    if (hide)
      std::copy(kept.begin(), kept.end(), connectivity->GetPointer(0));
    else
      std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + cells, vtkIdType{0});
    vertices_->SetData(offsets, connectivity);
    vertexCount_ = cells;
    vertexAll_ = !hide;
  }
  cloud_->Modified();
}

int PointCloudLayer::drawnPointCount() const {
  refresh();
  return static_cast<int>(cloud_->GetNumberOfVerts());
}

void PointCloudLayer::setPointSize(float pixels) { actor_->GetProperty()->SetPointSize(pixels); }
int PointCloudLayer::pointCount() const { return static_cast<int>(cloud_->GetNumberOfPoints()); }
vtkActor* PointCloudLayer::actor() const {
  refresh();
  return actor_;
}

}  // namespace hv
