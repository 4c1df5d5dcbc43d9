// A hand skeleton in the 3D scene: one line per bone and a ball (or, for the second run, a square) per
// joint, drawn in one of the five skeleton styles (hv/widgets/SkeletonStyle.h). Every bone has a dark
// outline: the depth colours of the cloud behind run through the styles' hues (magenta, amber), and a
// bone of the cloud's own colour would vanish into it.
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

  // The bones and joints into `renderer`, their outline into `outlines`: a layer under it, so that no
  // outline hides a bone (its own or another skeleton's).
  void addTo(vtkRenderer* renderer, vtkRenderer* outlines);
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
  static constexpr float kOutlinePx = 1.5f;  // on each side of a bone, at a device pixel ratio of 1
  widgets::SkeletonStyle style_;
  vtkNew<vtkPolyData> lines_;
  vtkNew<vtkPolyData> bones_;  // the bones alone, for the outline
  vtkNew<vtkActor> actor_;
  vtkNew<vtkActor> outline_;
  bool wanted_ = true, hasJoints_ = false;
};

}  // namespace hv
