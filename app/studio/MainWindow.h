// The studio's main window: the scene in the centre, the docks around it, the menus; a layout that
// wires the document, its widgets, the reactions and the behaviours together, with no logic of its own.
#pragma once

#include <QMainWindow>
#include <QString>

class QStackedWidget;

namespace hv::widgets {
class SceneView;
class StudioDocument;
}  // namespace hv::widgets

namespace hv::studio {

class LocatorReaction;
class StatusReporter;
class WindowStateBehavior;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  widgets::StudioDocument* document() const { return document_; }
  widgets::SceneView* sceneView() const { return scene_; }
  StatusReporter* reporter() const { return reporter_; }
  WindowStateBehavior* windowStateBehavior() const { return windowState_; }
  // Batch mode (--screenshot, tests): no dialogs, errors go to stderr.
  void setBatchMode(bool batch);
  // What the command line and tests open; on failure the reason is reported and false returned.
  bool openRecording(const QString& path);
  bool openModel(const QString& directory);
  // What centres the crops (gt, auto, default, file:PATH, as --locator); false, said, when it cannot.
  bool setLocator(const QString& name);
  // View › Teaching Mode at pipeline stage `stage`.
  void showTeachingMode(int stage);

 private:
  void createScene();
  void createFileMenu();
  void createEditMenu();
  void createViewMenu();
  void createAnalysisMenu();
  void createDocks();
  void createTimelineDock();
  void createAnnotationDock();
  void createTeachingDock();
  void createHelpMenu();
  QMenu* viewMenu_ = nullptr;
  QAction* teachingAction_ = nullptr;
  LocatorReaction* locator_ = nullptr;
  WindowStateBehavior* windowState_ = nullptr;
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  QStackedWidget* centre_ = nullptr;
  widgets::SceneView* scene_ = nullptr;
};

}  // namespace hv::studio
