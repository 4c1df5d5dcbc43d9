// Skeleton actor: bones as lines drawn as tubes and joints as points drawn as spheres, unlit so that the
// style's colour is exact on screen.
#include "hv/widgets/SkeletonLayer.h"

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

SkeletonLayer::SkeletonLayer(const widgets::SkeletonStyle& style) : style_(style) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines_);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetRenderLinesAsTubes(true);
  actor_->GetProperty()->SetRenderPointsAsSpheres(!style_.squareJoints);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputData(bones_);
  outlineMapper->ScalarVisibilityOff();
  outline_->SetMapper(outlineMapper);
  outline_->GetProperty()->LightingOff();
  outline_->GetProperty()->SetRenderLinesAsTubes(true);
  outline_->GetProperty()->SetColor(0.06, 0.06, 0.08);
  setPixelScale(1);
  actor_->VisibilityOff();
  outline_->VisibilityOff();
}

SkeletonLayer::~SkeletonLayer() = default;

void SkeletonLayer::addTo(vtkRenderer* renderer, vtkRenderer* outlines) {
  renderer->AddActor(actor_);
  outlines->AddActor(outline_);
}

void SkeletonLayer::setPixelScale(double scale) {
  actor_->GetProperty()->SetLineWidth(static_cast<float>(style_.lineWidthPx * scale));
  actor_->GetProperty()->SetPointSize(static_cast<float>(style_.jointSizePx * scale));
  outline_->GetProperty()->SetLineWidth(static_cast<float>((style_.lineWidthPx + 2 * kOutlinePx) * scale));
}

void SkeletonLayer::setVisible(bool visible) {
  wanted_ = visible;
  actor_->SetVisibility(wanted_ && hasJoints_);
  outline_->SetVisibility(wanted_ && hasJoints_);
}

bool SkeletonLayer::isVisible() const { return actor_->GetVisibility() != 0; }

void SkeletonLayer::setJoints(const JointLayout& layout, const Eigen::MatrixX3d& joints) {
  hasJoints_ = joints.rows() == layout.jointCount() && joints.rows() > 0;
  actor_->SetVisibility(wanted_ && hasJoints_);
  outline_->SetVisibility(wanted_ && hasJoints_);
  if (!hasJoints_) return;
  vtkNew<vtkPoints> points;
  for (Eigen::Index i = 0; i < joints.rows(); ++i) points->InsertNextPoint(joints(i, 0), joints(i, 1), joints(i, 2));
  vtkNew<vtkCellArray> lines, vertices;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  auto colourOf = [&](int joint) {
    return style_.perFinger ? fingerColour(layout.jointFingers[static_cast<size_t>(joint)]) : style_.rgb;
  };
  // Cell data is ordered vertices first, then lines, whatever order they are inserted in.
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    vertices->InsertNextCell(1, &i);
    colours->InsertNextTypedTuple(colourOf(static_cast<int>(i)).data());
  }
  for (const auto& [a, b] : layout.bones) {
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
    colours->InsertNextTypedTuple(colourOf(b).data());
  }
  lines_->SetPoints(points);
  lines_->SetVerts(vertices);
  lines_->SetLines(lines);
  lines_->GetCellData()->SetScalars(colours);
  lines_->Modified();
  bones_->SetPoints(points);
  bones_->SetLines(lines);
  bones_->Modified();
}

}  // namespace hv
