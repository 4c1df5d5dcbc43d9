// A hand skeleton in the 3D scene: one line per bone and a ball (or, for the second run, a square) per
// joint, drawn in one of the five skeleton styles (hv/widgets/SkeletonStyle.h).
#pragma once

#include "hv/core/JointLayout.h"
#include "hv/widgets/SkeletonStyle.h"

#include <vtkNew.h>
#include <Eigen/Core>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace hv {

class SkeletonLayer {
 public:
  explicit SkeletonLayer(const widgets::SkeletonStyle& style);
  ~SkeletonLayer();

  void addTo(vtkRenderer* renderer);
  // Joints (rows, original camera mm) in `layout`; an empty matrix hides the skeleton.
  void setJoints(const JointLayout& layout, const Eigen::MatrixX3d& jointsMm);
  void setVisible(bool visible);
  // Shown: wanted and with joints to draw.
  bool isVisible() const;
  bool hasJoints() const { return hasJoints_; }
  bool isWanted() const { return wanted_; }
  // Line widths and joint sizes are in device pixels: scale them by the widget's device pixel ratio.
  void setPixelScale(double scale);
  const widgets::SkeletonStyle& style() const { return style_; }

 private:
  widgets::SkeletonStyle style_;
  vtkNew<vtkPolyData> lines_;
  vtkNew<vtkActor> actor_;
  bool wanted_ = true, hasJoints_ = false;
};

}  // namespace hv
