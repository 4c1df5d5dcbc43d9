// The studio's 3D scene of the document's current frame: its point cloud, the crop cube, the 25 virtual
// cameras coloured by the active network's confidence (or, in compare mode, by who picks them) and four
// skeletons (ground truth, fused, the picked view's, the corrected joints) drawn over the cloud.
// Hovering a camera describes it; a click on one picks that view in the document.
#pragma once

#include "hv/widgets/VtkViewWidget.h"

#include <QPoint>
#include <QString>
#include <memory>

class vtkActor;
class vtkOutlineSource;

namespace hv {
class CameraRigLayer;
class PointCloudLayer;
class SkeletonLayer;
}  // namespace hv

namespace hv::widgets {

class StudioDocument;

class SceneView : public VtkViewWidget {
  Q_OBJECT

 public:
  enum class Skeleton { Truth, Fused, Picked, Corrected };

  explicit SceneView(StudioDocument* document, QWidget* parent = nullptr);
  ~SceneView() override;

  void setSkeletonVisible(Skeleton skeleton, bool visible);
  // The original camera, or looking through virtual camera `view` of the rig (from its place on the
  // sphere towards the hand centre, as that view was rendered); nothing before the frame's analysis.
  void lookThroughOriginalCamera();
  void lookThroughVirtualCamera(int view);
  // The rig camera drawn nearest to widget point `point` (within a few pixels), or -1.
  int cameraAt(const QPoint& point) const;
  QString cameraDescription(int view) const;
  int pointCount() const;

 signals:
  void message(const QString& text);  // for the status bar

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  void showFrame();
  void showAnalysis();
  void showCorrection();
  void placeCamera();

  StudioDocument* document_;
  std::unique_ptr<PointCloudLayer> cloud_;
  std::unique_ptr<CameraRigLayer> rig_;
  std::unique_ptr<SkeletonLayer> truth_, fused_, picked_, corrected_;
  vtkActor* cubeActor_ = nullptr;
  vtkOutlineSource* cubeOutline_ = nullptr;
  QPoint press_;               // where a click began (a drag rotates instead of picking)
  bool cameraPlaced_ = false;  // the frame's three-quarter view has been set up
};

}  // namespace hv::widgets
