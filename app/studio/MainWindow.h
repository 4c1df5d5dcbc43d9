// The studio's main window: menus, the central 3D view, docks and the status bar; logic lives in reactions.
#pragma once

#include <QImage>
#include <QMainWindow>
#include <memory>

class QLabel;
class QStackedWidget;
class vtkActor;
class vtkOutlineSource;

namespace hv {
class CameraRigLayer;
class PointCloudLayer;
class VtkViewWidget;
}

namespace hv::studio {

class StudioDocument;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a file; on failure shows the message (a dialog, or stderr in batch mode) and keeps what was open.
  bool openRecording(const QString& path);
  // Batch mode (--screenshot): no dialogs, errors go to stderr.
  void setBatchMode(bool batch) { batch_ = batch; }
  void reportError(const QString& message);

  QImage windowImage();
  QImage sceneImage();
  VtkViewWidget* sceneView() const { return sceneView_; }
  StudioDocument* document() const { return document_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void createDocks();
  void showDocument();

  StudioDocument* document_;
  QStackedWidget* centre_;
  VtkViewWidget* sceneView_;
  QLabel* frameInfo_;
  QLabel* deviceLabel_;
  std::unique_ptr<PointCloudLayer> cloud_;
  std::unique_ptr<CameraRigLayer> rig_;
  vtkActor* cubeActor_ = nullptr;
  vtkOutlineSource* cubeOutline_ = nullptr;
  bool batch_ = false;
};

}  // namespace hv::studio
