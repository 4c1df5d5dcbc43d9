// A hand skeleton in the 3D scene: one line per bone, coloured by finger, and a ball per joint.
#pragma once

#include <array>
#include <optional>

#include "hv/core/JointLayout.h"

#include <Eigen/Core>
#include <vtkNew.h>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace hv {

class SkeletonLayer {
 public:
  // `brightness` scales the finger colours (ground truth is drawn dimmer than the estimate).
  explicit SkeletonLayer(double lineWidth = 4, double brightness = 1.0);
  ~SkeletonLayer();

  void addTo(vtkRenderer* renderer);
  // Joints (rows, original camera mm) in `layout`; an empty matrix hides the skeleton.
  void setJoints(const JointLayout& layout, const Eigen::MatrixX3d& jointsMm);
  void setVisible(bool visible);
  bool isVisible() const;
  // One colour for every bone instead of the finger colours (the annotator's corrected skeleton).
  void setUniformColour(const std::array<unsigned char, 3>& rgb) { uniform_ = rgb; }

 private:
  double brightness_;
  std::optional<std::array<unsigned char, 3>> uniform_;
  vtkNew<vtkPolyData> lines_;
  vtkNew<vtkActor> actor_;
  bool wanted_ = true, hasJoints_ = false;
};

}  // namespace hv
