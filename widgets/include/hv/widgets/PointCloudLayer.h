// A coloured point cloud in a VTK scene (the hand's depth points, or any test cloud).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>
#include <vtkNew.h>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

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
  int pointCount() const;
  vtkActor* actor() const;

 private:
  vtkNew<vtkPolyData> cloud_;
  vtkNew<vtkActor> actor_;
};

}  // namespace hv
