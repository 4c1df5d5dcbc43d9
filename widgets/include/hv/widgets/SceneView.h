// The studio's 3D scene of the document's current frame: its point cloud (the crop cube's points standing
// out), the crop cube, the 25 virtual cameras on their sphere cap coloured by the active network's
// confidence (or, in compare mode, by who picks them) with the selected ones labelled, five skeletons
// (ground truth, fused, the picked view's, the corrected joints, a second run's fused estimate) and a
// legend, all drawn by VTK so that exports keep them. The camera stays where the user put it across
// frames; named viewpoints and the teaching mode's stages move it with a short animation. Hovering a
// camera describes it; a click on one picks that view in the document.
#pragma once

#include "hv/widgets/VtkViewWidget.h"

#include <Eigen/Core>
#include <QPoint>
#include <QRect>
#include <QString>
#include <array>
#include <memory>
#include <optional>
#include <vector>

class QTimer;
class QVariantAnimation;
class vtkActor;
class vtkOutlineSource;
class vtkRenderer;

namespace hv {
class CameraRigLayer;
class PointCloudLayer;
class SceneOverlayImage;
class SkeletonLayer;
}  // namespace hv

namespace hv::widgets {

class StudioDocument;

class SceneView : public VtkViewWidget {
  Q_OBJECT

 public:
  enum class Skeleton { Truth, Fused, Picked, Corrected, SecondRun };
  // Where the named viewpoints look from. Overview is the default view and `r`: the hand and all 25
  // cameras from one oblique direction, the same from wherever the camera was.
  enum class Viewpoint { Overview, OriginalCamera, Side, Top };

  explicit SceneView(StudioDocument* document, QWidget* parent = nullptr);
  ~SceneView() override;

  void setSkeletonVisible(Skeleton skeleton, bool visible);
  bool isSkeletonShown(Skeleton skeleton) const;
  // Moves the camera to a named viewpoint (nothing before the frame's analysis but the original camera).
  void showViewpoint(Viewpoint viewpoint);
  // `r`, View › Reset Camera: the overview.
  void resetCamera() override;
  // The original camera, or looking through virtual camera `view` of the rig (from its place on the
  // sphere towards the hand centre, as that view was rendered); nothing before the frame's analysis.
  void lookThroughOriginalCamera();
  void lookThroughVirtualCamera(int view);
  // Camera moves last `ms` milliseconds (0: at once, as tests want); the setting scene/cameraAnimationMs.
  void setCameraAnimationMs(int ms);
  int cameraAnimationMs() const { return animationMs_; }
  bool isCameraMoving() const;
  // Points outside the crop cube hidden (true) or dimmed (false, the default).
  void setHideOutsideCrop(bool hide);
  bool hidesOutsideCrop() const { return hideOutside_; }
  // The selected cameras' labels (index, weight); on by default.
  void setCameraLabelsVisible(bool visible);
  // Teaching mode: shows stage `stage` of the method (PipelineStrip::Stage); -1 leaves teaching mode and
  // shows everything again, leaving the camera where it is.
  void showTeachingStage(int stage);
  int teachingStage() const { return stage_; }

  // The rig camera drawn nearest to widget point `point` (within a few pixels), or -1.
  int cameraAt(const QPoint& point) const;
  QString cameraDescription(int view) const;
  int pointCount() const;
  int drawnPointCount() const;
  // For tests and benchmarks: the views labelled in the scene, the legend's rectangle (device pixels,
  // y down) and the rig layer.
  std::vector<int> labelledViews() const;
  QRect legendRect() const;
  // Where view `view`'s label is drawn (device pixels, y down), as of the last frame; empty when it has none.
  QRect labelRect(int view) const;
  // The text of view `view`'s label ("17 · 40%"), as of the last frame; empty when it has none.
  QString labelText(int view) const;
  const CameraRigLayer* rigLayer() const { return rig_.get(); }

 signals:
  void message(const QString& text);  // for the status bar

 protected:
  void paintGL() override;
  void changeEvent(QEvent* event) override;
  void resizeGL(int width, int height) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Pose {
    Eigen::Vector3d position, focal, up;
    double viewAngleDeg;
  };
  void showFrame();
  void showAnalysis();
  void showCorrection();
  void showSecondRun();
  // The skeleton layers in the order of Skeleton.
  std::array<SkeletonLayer*, 5> skeletonLayers() const;
  void showLegend();
  // Lifts the labels that would cover one another, for the camera about to be drawn.
  void arrangeLabels();
  double labelLift() const;  // a label's bottom edge over its camera, device pixels
  // Display pixels (x right, y up) where `xyz` lands, or nothing behind the eye.
  std::optional<Eigen::Vector2d> displayPoint(const Eigen::Vector3d& xyz) const;
  void placeInitialCamera();
  // The camera is still where the scene put it by itself (the first overview, `r`): neither the user nor
  // a viewpoint moved it since.
  bool cameraIsAutomatic() const;
  void updateCloudEmphasis();
  Pose currentPose() const;
  void applyPose(const Pose& pose);
  // `throughView`: the rig camera the pose looks through (its frustum is not drawn), or -1.
  void moveTo(const Pose& pose, int ms, int throughView = -1);
  void stopCameraMotion();
  // The camera looking along -`towardsEye` with `up`, far enough that every point is in the picture.
  Pose framing(const Eigen::Vector3d& towardsEye, const Eigen::Vector3d& up, const std::vector<Eigen::Vector3d>& points,
               double viewAngleDeg = 30) const;
  std::vector<Eigen::Vector3d> rigAndHandPoints() const;
  std::vector<Eigen::Vector3d> cubeCorners() const;
  std::optional<Pose> viewpointPose(Viewpoint viewpoint) const;
  std::optional<Pose> virtualCameraPose(int view) const;
  double pixelScale() const;
  double textScale() const;
  double legendReserve() const;

  StudioDocument* document_;
  std::unique_ptr<PointCloudLayer> cloud_;
  std::unique_ptr<CameraRigLayer> rig_;
  std::unique_ptr<SkeletonLayer> truth_, fused_, picked_, corrected_, secondRun_;
  std::unique_ptr<SceneOverlayImage> legend_;
  std::vector<std::unique_ptr<SceneOverlayImage>> labels_;
  // What the legend and each label image show: painted again only when it changes.
  QString legendKey_;
  std::vector<QString> labelKeys_;
  std::vector<double> labelLift_;  // each label's current lift (device pixels)
  std::vector<int> labelled_;
  vtkRenderer* overlay_ = nullptr;
  vtkActor* cubeActor_ = nullptr;
  vtkOutlineSource* cubeOutline_ = nullptr;
  QVariantAnimation* animation_ = nullptr;
  QTimer* orbit_ = nullptr;
  int animationMs_ = 400;
  bool hideOutside_ = false;
  bool labelsWanted_ = true;
  int stage_ = -1;
  int throughView_ = -1;
  bool stagePending_ = false;
  bool applyingStage_ = false;  // a teaching stage chosen before the frame's analysis came
  std::array<bool, 5> userSkeletons_{true, true, true, true, true};  // outside teaching mode
  std::optional<Pose> userPose_;  // the camera before teaching mode; none where the scene had placed it
  int userThroughView_ = -1;
  QPoint press_;                  // where a click began (a drag rotates instead of picking)
  std::optional<Pose> autoPose_;  // where the scene last put the camera by itself
  bool cameraPlaced_ = false;     // the recording's first overview has been set up; after it, the user's
};

}  // namespace hv::widgets
