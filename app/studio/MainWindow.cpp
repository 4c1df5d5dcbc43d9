// The main window's layout and wiring.
#include "MainWindow.h"

#include "PanelScrollArea.h"
#include "StatusReporter.h"
#include "behaviors/AnnotationRecoveryBehavior.h"
#include "behaviors/DockShareBehavior.h"
#include "behaviors/DropToOpenBehavior.h"
#include "behaviors/LibraryMessagesBehavior.h"
#include "behaviors/PlaybackBehavior.h"
#include "behaviors/TeachingSceneBehavior.h"
#include "behaviors/UnsavedChangesBehavior.h"
#include "behaviors/WholePanelBehavior.h"
#include "behaviors/WindowStateBehavior.h"
#include "hv/core/Version.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"
#include "hv/widgets/FrameFilterBox.h"
#include "hv/widgets/FrameInfoPanel.h"
#include "hv/widgets/FrameSpinBox.h"
#include "hv/widgets/JointCorrectionTool.h"
#include "hv/widgets/MetricsWidget.h"
#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/SelectionPanel.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/SweepStatusLabel.h"
#include "hv/widgets/TimelineWidget.h"
#include "hv/widgets/ViewGallery.h"
#include "reactions/AboutReaction.h"
#include "reactions/AnalyseAllReaction.h"
#include "reactions/CameraPresetReaction.h"
#include "reactions/CropHighlightReaction.h"
#include "reactions/ExportCorrectionsReaction.h"
#include "reactions/ExportResultsReaction.h"
#include "reactions/ExportScreenshotReaction.h"
#include "reactions/ExportVideoReaction.h"
#include "reactions/FrameStepReaction.h"
#include "reactions/ImportComparisonReaction.h"
#include "reactions/LanguageMenuReaction.h"
#include "reactions/LocatorReaction.h"
#include "reactions/LookThroughViewReaction.h"
#include "reactions/NextDisagreementReaction.h"
#include "reactions/NextMatchReaction.h"
#include "reactions/NextWorstReaction.h"
#include "reactions/OpenModelReaction.h"
#include "reactions/OpenRecordingReaction.h"
#include "reactions/OpenResultsReaction.h"
#include "reactions/PresenterModeReaction.h"
#include "reactions/RecentFilesReaction.h"
#include "reactions/ReseedHandReaction.h"
#include "reactions/SaveAnnotationsReaction.h"
#include "reactions/ShortcutsReaction.h"
#include "reactions/SkeletonVisibilityReaction.h"
#include "reactions/TeachingModeReaction.h"
#include "reactions/UserGuideReaction.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>

namespace hv::studio {

using widgets::StudioDocument;

namespace {
// News fades: a message says what just happened, not what the window shows now.
constexpr int kStatusMs = 8000;
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), document_(new StudioDocument(this)), reporter_(new StatusReporter(this)) {
  setWindowTitle(tr("HandView Studio[*]"));
  connect(reporter_, &StatusReporter::statusChanged, statusBar(),
          [this](const QString& m) { statusBar()->showMessage(m, kStatusMs); });
  connect(document_, &StudioDocument::problem, reporter_, &StatusReporter::error);
  createScene();
  createFileMenu();
  createEditMenu();
  createViewMenu();
  createAnalysisMenu();
  createDocks();
  createTimelineDock();
  createAnnotationDock();
  createTeachingDock();
  // The first window is the size the user guide's pictures and the look baselines are of, where the
  // screen has the room.
  windowState_ = new WindowStateBehavior(this, {1280, 800});
  // A first start takes the gallery's share of the default window (its 420 px of 1280) at any size.
  new DockShareBehavior(this, findChild<QDockWidget*>("galleryDock"),
                        windowState_->restoredLayout() ? 0 : 420.0 / 1280);
  new TeachingModeReaction(teachingAction_, findChild<QDockWidget*>("pipelineDock"), windowState_);
  QAction* presenter = viewMenu_->addAction(tr("&Presenter Mode"));
  presenter->setObjectName("presenterMode");
  presenter->setShortcut(QKeySequence(Qt::Key_F11));
  new PresenterModeReaction(presenter, this, windowState_);
  createHelpMenu();

  auto* device = new QLabel(cudaUsable() ? tr("Device: CUDA") : tr("Device: CPU"), this);
  device->setObjectName("deviceStatus");
  statusBar()->addPermanentWidget(device);
  statusBar()->showMessage(tr("Ready"), kStatusMs);
  connect(document_, &StudioDocument::analysisReady, device, [this, device](int index) {
    if (index != document_->frameIndex()) return;
    const QString name = cudaUsable() ? "CUDA" : "CPU";
    // Results files and the cache keep no timings: a frame read from them took no analysis time here.
    const double ms = document_->analysis(index)->timings.totalMs();
    device->setText(ms > 0 ? tr("Device: %1 \u00b7 analysis %2 ms").arg(name).arg(ms, 0, 'f', 0)
                           : tr("Device: %1 \u00b7 analysis read from file").arg(name));
    device->setToolTip(document_->analysisSource());
  });
  connect(document_, &StudioDocument::analysingChanged, this, [this](bool busy) {
    if (busy)
      statusBar()->showMessage(tr("Analysing frame %1\u2026").arg(document_->analysingFrame() + 1));
    else
      statusBar()->clearMessage();
  });
  connect(document_, &StudioDocument::frameChanged, this, [this] {
    statusBar()->clearMessage();  // what was said was about the frame before
    setWindowTitle(tr("%1, frame %2 of %3[*] \u2014 HandView Studio")
                       .arg(QString::fromStdString(document_->recording()->name()))
                       .arg(document_->frameIndex() + 1)
                       .arg(document_->frameCount()));
    centre_->setCurrentWidget(scene_);
  });

  auto* save = findChild<SaveAnnotationsReaction*>();
  new UnsavedChangesBehavior(this, document_, save, reporter_);  // after the window state: its filter runs first
  new DropToOpenBehavior(this, document_, reporter_);
  new AnnotationRecoveryBehavior(document_, reporter_, this);
  new LibraryMessagesBehavior(reporter_);
  document_->loadDefaultModel();
}

MainWindow::~MainWindow() = default;

void MainWindow::setBatchMode(bool batch) { reporter_->setBatchMode(batch); }

bool MainWindow::openRecording(const QString& path) { return OpenRecordingReaction::open(document_, reporter_, path); }

bool MainWindow::openModel(const QString& directory) {
  return OpenModelReaction::open(document_, reporter_, directory);
}

void MainWindow::showTeachingMode(int stage) {
  teachingAction_->setChecked(true);
  findChild<widgets::PipelineStrip*>()->showStage(stage);
}

void MainWindow::createScene() {
  centre_ = new QStackedWidget(this);
  auto* empty =
      new QLabel(tr("<h2>HandView Studio</h2><p>Open a recording or a depth image (File \u203a Open\u2026).</p>"
                    "<p style='color:gray'>HandView recordings, folders of 16-bit depth PNGs (mm) or single PNGs.<br>"
                    "The demo recording: resources/demo.</p>"),
                 centre_);
  empty->setAlignment(Qt::AlignCenter);
  // Wrapped: a hidden page's minimum is still the stack's, and one line of this text in presenter mode's
  // larger type would take the width of the docks beside the scene.
  empty->setWordWrap(true);
  empty->setObjectName("emptyState");
  scene_ = new widgets::SceneView(document_, centre_);
  connect(scene_, &widgets::SceneView::message, reporter_, &StatusReporter::status);
  centre_->addWidget(empty);
  centre_->addWidget(scene_);
  setCentralWidget(centre_);
}

void MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open\u2026"));
  open->setShortcut(QKeySequence::Open);
  new OpenRecordingReaction(open, document_, reporter_, OpenRecordingReaction::Kind::File);
  QAction* openFolder = file->addAction(tr("Open &Folder\u2026"));
  openFolder->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
  new OpenRecordingReaction(openFolder, document_, reporter_, OpenRecordingReaction::Kind::Folder);
  new RecentFilesReaction(file->addMenu(tr("Open &Recent")), document_, reporter_);
  new OpenModelReaction(file->addAction(tr("Open &Model\u2026")), document_, reporter_);
  file->addSeparator();
  using Frames = ExportResultsReaction::Frames;
  new ExportResultsReaction(file->addAction(tr("Export Results of This &Frame\u2026")), document_, reporter_,
                            Frames::Current);
  new ExportResultsReaction(file->addAction(tr("Export Results of &All Frames\u2026")), document_, reporter_,
                            Frames::All);
  new ImportComparisonReaction(file->addAction(tr("&Import Results for Comparison\u2026")), document_, reporter_);
  new OpenResultsReaction(file->addAction(tr("Open &Results\u2026")), document_, reporter_,
                          OpenResultsReaction::Kind::Results);
  new OpenResultsReaction(file->addAction(tr("Compare with R&un\u2026")), document_, reporter_,
                          OpenResultsReaction::Kind::SecondRun);
  file->addSeparator();
  QAction* saveAnnotations = file->addAction(tr("Save &Annotations"));
  saveAnnotations->setShortcut(QKeySequence::Save);
  new SaveAnnotationsReaction(saveAnnotations, document_, reporter_);
  new ExportCorrectionsReaction(file->addAction(tr("Export &Corrected Joints\u2026")), document_, reporter_);
  file->addSeparator();
  QAction* screenshot = file->addAction(tr("Export &Screenshot\u2026"));
  screenshot->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
  new ExportScreenshotReaction(screenshot, scene_, document_, reporter_);
  new ExportVideoReaction(file->addAction(tr("Export &Video\u2026")), document_, reporter_);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);
}

void MainWindow::createEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QUndoStack* stack = document_->annotations()->undoStack();
  QAction* undo = stack->createUndoAction(edit, tr("&Undo"));
  undo->setShortcuts(QKeySequence::Undo);
  QAction* redo = stack->createRedoAction(edit, tr("&Redo"));
  redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  edit->addAction(undo);
  edit->addAction(redo);
}

void MainWindow::createViewMenu() {
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->setObjectName("viewMenu");
  using Preset = CameraPresetReaction::Preset;
  QAction* reset = viewMenu_->addAction(tr("&Rig Overview (Reset Camera)"));
  // A plain R as well, as in ParaView and F3D: window-wide, so that it works whichever dock has the focus.
  reset->setShortcuts({QKeySequence(tr("R")), QKeySequence(tr("Ctrl+R")), QKeySequence(tr("Ctrl+1"))});
  new CameraPresetReaction(reset, scene_, document_, reporter_, Preset::Reset);
  QAction* original = viewMenu_->addAction(tr("&Original Camera"));
  original->setShortcut(QKeySequence(tr("Ctrl+0")));
  new CameraPresetReaction(original, scene_, document_, reporter_, Preset::OriginalCamera);
  QAction* through = viewMenu_->addAction(tr("Look &Through Picked View"));
  through->setShortcut(QKeySequence(tr("Ctrl+L")));
  through->setToolTip(tr("Click a view in the gallery first"));
  new CameraPresetReaction(through, scene_, document_, reporter_, Preset::PickedView);
  QAction* side = viewMenu_->addAction(tr("&Side View"));
  side->setShortcut(QKeySequence(tr("Ctrl+2")));
  new CameraPresetReaction(side, scene_, document_, reporter_, Preset::Side);
  QAction* top = viewMenu_->addAction(tr("To&p View"));
  top->setShortcut(QKeySequence(tr("Ctrl+3")));
  new CameraPresetReaction(top, scene_, document_, reporter_, Preset::Top);
  QAction* lookThrough = viewMenu_->addAction(tr("Look Through &View\u2026"));
  lookThrough->setShortcut(QKeySequence(tr("Ctrl+Shift+L")));
  new LookThroughViewReaction(lookThrough, scene_, document_, reporter_);
  QAction* crop = viewMenu_->addAction(tr("&Hide Points Outside the Crop"));
  crop->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));
  new CropHighlightReaction(crop, scene_);
  viewMenu_->addSeparator();
  QMenu* skeletons = viewMenu_->addMenu(tr("&Skeletons"));
  using Skeleton = widgets::SceneView::Skeleton;
  new SkeletonVisibilityReaction(skeletons->addAction(tr("&Ground Truth")), scene_, Skeleton::Truth, "truth");
  new SkeletonVisibilityReaction(skeletons->addAction(tr("&Fused Estimate")), scene_, Skeleton::Fused, "fused");
  new SkeletonVisibilityReaction(skeletons->addAction(tr("&Picked View's Estimate")), scene_, Skeleton::Picked,
                                 "picked");
  new SkeletonVisibilityReaction(skeletons->addAction(tr("&Corrected Joints")), scene_, Skeleton::Corrected,
                                 "corrected");
  new SkeletonVisibilityReaction(skeletons->addAction(tr("&Second Run's Estimate")), scene_, Skeleton::SecondRun,
                                 "second_run");
  viewMenu_->addSeparator();
  QAction* next = viewMenu_->addAction(tr("&Next Frame"));
  next->setShortcut(QKeySequence(Qt::Key_PageDown));
  new FrameStepReaction(next, document_, 1);
  QAction* previous = viewMenu_->addAction(tr("&Previous Frame"));
  previous->setShortcut(QKeySequence(Qt::Key_PageUp));
  new FrameStepReaction(previous, document_, -1);
  viewMenu_->addSeparator();
  new LanguageMenuReaction(viewMenu_->addMenu(tr("&Language")), reporter_);
  viewMenu_->addSeparator();
}

void MainWindow::createAnalysisMenu() {
  QMenu* analysis = menuBar()->addMenu(tr("&Analysis"));
  analysis->setObjectName("analysisMenu");
  locator_ = new LocatorReaction(analysis->addMenu(tr("Hand &Locator")), document_, reporter_);
  QAction* reseed = analysis->addAction(tr("&Click the Hand in the 3D View"));
  reseed->setShortcut(QKeySequence(tr("Ctrl+K")));
  reseed->setToolTip(tr("Centre this frame's crop on the hand where you click; the frames after follow it"));
  new ReseedHandReaction(reseed, scene_, document_, reporter_);
}

bool MainWindow::setLocator(const QString& name) { return locator_->choose(name); }

void MainWindow::createHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* guide = help->addAction(tr("&User Guide"));
  guide->setShortcut(QKeySequence::HelpContents);
  new UserGuideReaction(guide, this);
  QAction* keys = help->addAction(tr("&Keyboard Shortcuts"));
  keys->setShortcut(QKeySequence(tr("Ctrl+/")));
  new ShortcutsReaction(keys, this);
  help->addSeparator();
  new AboutReaction(help->addAction(tr("&About HandView Studio")), this);
}

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    widget->setParent(d);
    d->setWidget(widget);
    addDockWidget(area, d);
    viewMenu_->addAction(d->toggleViewAction());
    return d;
  };
  auto* frameInfo = new widgets::FrameInfoPanel(document_, scene_);
  auto* frame = new PanelScrollArea(frameInfo, this);
  frame->setWholeLines([frameInfo](int width, int atMost) { return frameInfo->wholeLinesHeight(width, atMost); });
  // Which frame, and what placed its crop, stay in view where the column has the room.
  new WholePanelBehavior(frame, [frameInfo](int width) { return frameInfo->essentialHeightForWidth(width); });
  dock(tr("Frame"), "frameDock", frame, Qt::RightDockWidgetArea);
  auto* selection = new PanelScrollArea(new widgets::SelectionPanel(document_), this);
  new WholePanelBehavior(selection);
  dock(tr("Selection"), "selectionDock", selection, Qt::RightDockWidgetArea);
  dock(tr("Virtual Views"), "galleryDock", new widgets::ViewGallery(document_), Qt::LeftDockWidgetArea);
}

void MainWindow::createTimelineDock() {
  auto* dock = new QDockWidget(tr("Timeline"), this);
  dock->setObjectName("timelineDock");
  auto* panel = new QWidget(dock);
  auto* row = new QHBoxLayout(panel);
  row->setContentsMargins(6, 2, 6, 2);
  auto* play = new QToolButton(panel);
  play->setObjectName("play");
  play->setText(tr("Play"));
  play->setCheckable(true);
  play->setShortcut(QKeySequence(Qt::Key_Space));
  auto* loop = new QCheckBox(tr("Loop"), panel);
  loop->setChecked(true);
  auto* rate = new QLabel(panel);
  rate->setObjectName("playbackRate");
  new PlaybackBehavior(play, loop, rate, document_);
  auto* timeline = new widgets::TimelineWidget(document_, panel);
  auto* filter = new widgets::FrameFilterBox(document_->annotations(), panel);
  connect(filter, &widgets::FrameFilterBox::filterChanged, timeline, &widgets::TimelineWidget::setMarkFilter);
  // The buttons' actions belong to the window, so that their shortcuts work wherever the focus is.
  auto button = [&](const QString& text, const char* name, const QKeySequence& key) {
    auto* action = new QAction(text, this);
    action->setObjectName(QString(name) + "Action");
    action->setShortcut(key);
    addAction(action);
    auto* b = new QPushButton(text, panel);
    b->setObjectName(name);
    connect(b, &QPushButton::clicked, action, &QAction::trigger);
    return std::pair{action, b};
  };
  auto [matchAction, nextMatch] = button(tr("Next Match"), "nextMatch", QKeySequence(tr("Ctrl+J")));
  new NextMatchReaction(matchAction, document_, timeline, filter, reporter_);
  auto [worstAction, worst] = button(tr("Next Worst"), "nextWorst", QKeySequence(tr("Ctrl+W")));
  new NextWorstReaction(worstAction, document_, timeline, reporter_);
  QAction* disagreement = viewMenu_->addAction(tr("Next Biggest &Disagreement"));
  disagreement->setShortcut(QKeySequence(tr("Ctrl+D")));
  new NextDisagreementReaction(disagreement, document_, timeline, reporter_);
  auto [analyseAction, analyse] = button(tr("Analyse All"), "analyseAll", QKeySequence());
  new AnalyseAllReaction(analyseAction, document_);
  row->addWidget(play);
  row->addWidget(loop);
  row->addWidget(rate);
  row->addWidget(new widgets::FrameSpinBox(document_, panel));
  row->addWidget(timeline, 1);
  row->addWidget(filter);
  row->addWidget(nextMatch);
  row->addWidget(worst);
  row->addWidget(analyse);
  row->addWidget(new widgets::SweepStatusLabel(document_, panel));
  dock->setWidget(panel);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  viewMenu_->addAction(dock->toggleViewAction());

  auto* metricsDock = new QDockWidget(tr("Metrics"), this);
  metricsDock->setObjectName("metricsDock");
  metricsDock->setWidget(new widgets::MetricsWidget(document_, metricsDock));
  addDockWidget(Qt::RightDockWidgetArea, metricsDock);
  viewMenu_->addAction(metricsDock->toggleViewAction());
}

void MainWindow::createAnnotationDock() {
  auto* dock = new QDockWidget(tr("Annotation"), this);
  dock->setObjectName("annotationDock");
  auto* panel = new widgets::AnnotationPanel(document_);
  dock->setWidget(new PanelScrollArea(panel, dock));  // the panel is tall: scrolled rather than forcing a tall window
  addDockWidget(Qt::RightDockWidgetArea, dock);
  // A tab beside the metrics: the right column stays short enough for small screens.
  auto* metrics = findChild<QDockWidget*>("metricsDock");
  tabifyDockWidget(metrics, dock);
  metrics->raise();
  viewMenu_->addAction(dock->toggleViewAction());
  new widgets::JointCorrectionTool(document_, findChild<widgets::ViewGallery*>(), panel, this);
  connect(document_, &StudioDocument::recordingOpened, dock, [this, dock] {
    if (!document_->annotations()->set().frames().empty()) dock->raise();  // there is something to see
  });
}

void MainWindow::createTeachingDock() {
  // Teaching mode: the method's stages as a strip under the scene, off until asked for.
  auto* dock = new QDockWidget(tr("Pipeline (Teaching Mode)"), this);
  dock->setObjectName("pipelineDock");
  auto* strip = new widgets::PipelineStrip(document_);
  // The stage's text is read aloud to a room: the dock asks the others for the height the buttons and
  // the text take (the picture fills what is left); only on a screen too small for it does it scroll,
  // rather than growing the window.
  auto* scroll = new PanelScrollArea(strip, dock);
  dock->setWidget(scroll);
  new WholePanelBehavior(scroll, [strip](int width) { return strip->heightForWidth(width); });
  new TeachingSceneBehavior(strip, scene_, dock);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  splitDockWidget(findChild<QDockWidget*>("timelineDock"), dock, Qt::Vertical);  // under the timeline, full width
  dock->hide();
  // Its own action rather than the dock's toggle: teaching mode lays the window out for a while
  // (TeachingModeReaction), and the dock's toggle only shows it.
  teachingAction_ = viewMenu_->addAction(tr("&Teaching Mode"));
  teachingAction_->setObjectName("teachingMode");
  teachingAction_->setShortcut(QKeySequence(tr("Ctrl+T")));
  connect(strip, &widgets::PipelineStrip::stageChosen, this, [this](int stage) {
    if (stage == widgets::PipelineStrip::Views || stage == widgets::PipelineStrip::Poses)
      findChild<QDockWidget*>("galleryDock")->raise();
  });
}

}  // namespace hv::studio
