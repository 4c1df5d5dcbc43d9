// A coloured point cloud in a VTK scene (the hand's depth points, or any test cloud), optionally with the
// points inside a box (the hand's crop cube) standing out and the rest dimmed or hidden. Changes take
// effect when the renderers it was added to next draw (or compute their bounds): a frame step that sets
// the points and then the box rebuilds the cloud once.
#pragma once

#include <vtkNew.h>
#include <vtkWeakPointer.h>
#include <Eigen/Core>
#include <array>
#include <optional>
#include <utility>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkCellArray;
class vtkPolyData;
class vtkRenderer;
class vtkUnsignedCharArray;

namespace hv {

struct DepthFrame;

class PointCloudLayer {
 public:
  PointCloudLayer();
  ~PointCloudLayer();

  void addTo(vtkRenderer* renderer);
  // xyz (mm) with one RGB colour per point.
  void setPoints(const std::vector<Eigen::Vector3f>& xyz, const std::vector<std::array<unsigned char, 3>>& rgb);
  // Back-projects every measured pixel with depth in [nearMm, farMm], coloured from near (warm) to far (cool).
  void setDepthFrame(const DepthFrame& frame, float nearMm = 1, float farMm = 10000);
  void setPointSize(float pixels);
  // Points outside `box` (xmin, xmax, ymin, ymax, zmin, zmax in mm) drawn dimmed towards `background`, or
  // not at all; no box: every point in its own colour.
  enum class Outside { Dim, Hide };
  void setEmphasisBox(const std::optional<std::array<double, 6>>& box, Outside outside,
                      const std::array<unsigned char, 3>& background);
  // Points drawn (all of them, or only those inside the box while the outside is hidden).
  int drawnPointCount() const;
  int pointCount() const;
  vtkActor* actor() const;

 private:
  // The drawn colours and vertices from the points, their own colours and the box, when any changed.
  void refresh() const;
  std::vector<std::array<unsigned char, 3>> rgb_;  // each point's own colour
  std::optional<std::array<double, 6>> box_;
  Outside outside_ = Outside::Dim;
  std::array<unsigned char, 3> background_{0, 0, 0};
  vtkNew<vtkPolyData> cloud_;
  vtkNew<vtkUnsignedCharArray> colours_;
  vtkNew<vtkCellArray> vertices_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkCallbackCommand> beforeRender_;
  std::vector<std::pair<vtkWeakPointer<vtkRenderer>, unsigned long>> observed_;
  mutable bool stale_ = false;
  mutable long long vertexCount_ = -1;  // the vertex list: every point (vertexAll_) or those kept
  mutable bool vertexAll_ = false;
};

}  // namespace hv
