// The studio's main window: menus, the central 3D view, docks and the status bar; logic lives in reactions.
#pragma once

#include "hv/core/RayTriangulation.h"

#include <Eigen/Core>
#include <QImage>
#include <QMainWindow>
#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QSpinBox;
class QTimer;
class QStackedWidget;
class vtkActor;
class vtkOutlineSource;

namespace hv {
class CameraRigLayer;
class PointCloudLayer;
class SkeletonLayer;
class VtkViewWidget;
}

namespace hv::studio {

class AnalysisController;
class AnnotationDocument;
class AnnotationPanel;
class MetricsWidget;
class PipelineStrip;
class RecordingSweep;
class SelectionPanel;
class TimelineWidget;
class StudioDocument;
class ViewGallery;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a file; on failure shows the message (a dialog, or stderr in batch mode) and keeps what was open.
  bool openRecording(const QString& path);
  // Loads a model bundle; on failure shows why and keeps the current model.
  bool openModel(const QString& directory);
  // Per-frame results (.json, .csv or UVD .txt) of the current frame or of all frames with the current
  // selection options, through the same RecordingAnalyzer as `handview analyze`; a cancellable progress
  // dialog unless in batch mode. Returns false (having said why) on failure or cancel.
  bool exportResults(const QString& path, bool allFrames);
  // Plays frames [first, last) into a video of the whole window (.avi MJPG or .mp4), each frame once its
  // analysis is shown; cancellable, and a cancelled or failed export leaves no file.
  bool exportVideo(const QString& path, int first, int last, double framesPerSecond = 10);
  // Writes the annotation sidecar; asks before overwriting one changed on disk (batch mode: refuses).
  // False (having said why) when nothing was saved.
  bool saveAnnotations();
  // The corrected joints as ground truth: UVD text for a .txt path, otherwise a HandView recording folder.
  bool exportCorrections(const QString& path);
  // Another method's UVD result file for the open recording (one line per frame, its camera), drawn on
  // the metrics' success curve beside ours. False (having said why) when it does not fit the recording.
  bool importComparison(const QString& path);
  MetricsWidget* metrics() const { return metrics_; }
  PipelineStrip* pipelineStrip() const { return pipelineStrip_; }
  // View > Teaching Mode at pipeline stage `stage`.
  void showTeachingMode(int stage);
  AnnotationDocument* annotations() const { return annotations_; }
  AnnotationPanel* annotationPanel() const { return annotationPanel_; }
  // Batch mode (--screenshot): no dialogs, errors go to stderr.
  void setBatchMode(bool batch) { batch_ = batch; }
  void reportError(const QString& message);

  QImage windowImage();
  QImage sceneImage();
  VtkViewWidget* sceneView() const { return sceneView_; }
  StudioDocument* document() const { return document_; }
  AnalysisController* analysis() const { return analysis_; }
  SelectionPanel* selectionPanel() const { return selection_; }
  ViewGallery* gallery() const { return gallery_; }
  RecordingSweep* sweep() const { return sweep_; }
  TimelineWidget* timeline() const { return timeline_; }
  // Timeline > Analyse All: every frame in the background, for the error strip and the metrics.
  void analyseAllFrames();
  void jumpToFrame(int index);
  // Scene camera presets: the original camera, or looking through virtual camera `view` of the rig
  // (from its position on the sphere towards the hand centre, as that view was rendered).
  void lookThroughOriginalCamera();
  void lookThroughVirtualCamera(int view);

 protected:
  void closeEvent(QCloseEvent* event) override;
  // A dropped folder or file opens: a model bundle (model.json inside) as the model, anything else as a recording.
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  // The scene's cameras: hovering one shows its angles, confidence and error; a click picks it everywhere.
  bool eventFilter(QObject* watched, QEvent* event) override;

 public:
  // The rig camera drawn nearest to widget point `point` of the scene (within a few pixels), or -1.
  int sceneCameraAt(const QPoint& point) const;
  QString cameraDescription(int view) const;

 protected:

 private:
  void createMenus();
  void createDocks();
  void showDocument();
  void showAnalysis();
  void createTimeline();
  void updateMetrics();
  void createAnnotationDock();
  void openAnnotations();
  void updateAnnotationView();
  void updateTimelineMarks();
  void startCorrection(const QString& source);
  void dragJoint(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished);
  void pickPoint(int view, const Eigen::Vector2d& uvCrop);
  QString boneWarnings(const Eigen::MatrixX3d& joints) const;

  StudioDocument* document_;
  QStackedWidget* centre_;
  VtkViewWidget* sceneView_;
  QLabel* frameInfo_;
  QLabel* deviceLabel_;
  std::unique_ptr<PointCloudLayer> cloud_;
  std::unique_ptr<CameraRigLayer> rig_;
  std::unique_ptr<SkeletonLayer> truthSkeleton_, fusedSkeleton_, pickedSkeleton_, correctedSkeleton_;
  AnnotationDocument* annotations_;
  AnnotationPanel* annotationPanel_ = nullptr;
  QComboBox* frameFilter_ = nullptr;
  std::optional<Ray> firstPick_;  // placing a joint: the ray of the first click
  int firstPickView_ = -1;
  int dragSerial_ = 0;            // one undo step per drag
  QPoint scenePress_;             // where a click on the scene began (a drag rotates instead of picking)
  AnalysisController* analysis_;
  SelectionPanel* selection_ = nullptr;
  ViewGallery* gallery_ = nullptr;
  RecordingSweep* sweep_;
  TimelineWidget* timeline_ = nullptr;
  MetricsWidget* metrics_ = nullptr;
  PipelineStrip* pipelineStrip_ = nullptr;
  QSpinBox* frameSpin_ = nullptr;
  QLabel* sweepLabel_ = nullptr;
  QTimer* playTimer_ = nullptr;
  QString timelinePath_;  // the recording the timeline was built for
  vtkActor* cubeActor_ = nullptr;
  vtkOutlineSource* cubeOutline_ = nullptr;
  bool batch_ = false;
};

}  // namespace hv::studio
