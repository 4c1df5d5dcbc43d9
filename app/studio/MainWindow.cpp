// Main window layout and the scene it shows for the open document.
#include "MainWindow.h"

#include "AnalysisController.h"
#include "AnnotationDocument.h"
#include "AnnotationPanel.h"
#include "MetricsWidget.h"
#include "PipelineStrip.h"
#include "Reactions.h"
#include "RecordingSweep.h"
#include "SelectionPanel.h"
#include "StudioDocument.h"
#include "TimelineWidget.h"
#include "ViewGallery.h"
#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticHand.h"
#include "hv/core/Version.h"
#include "hv/core/ViewGeometry.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/UvdResultFile.h"
#include "hv/io/VideoFile.h"
#include "hv/widgets/CameraRigLayer.h"
#include "hv/widgets/PointCloudLayer.h"
#include "hv/widgets/SkeletonLayer.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QScrollArea>
#include <QUndoStack>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QProgressDialog>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>
#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QMouseEvent>
#include <QToolTip>
#include <QPainter>
#include <QPixmap>
#include <QUrl>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>
#include <algorithm>
#include <numeric>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <optional>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace hv::studio {

namespace {
// Confidence (0..1 of the largest) -> a ramp from dim blue to warm yellow; unselected views darkened.
std::array<unsigned char, 3> confidenceColour(double t, bool selected) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = 40 + t * 215, g = 70 + t * 150, b = 140 - t * 90;
  const double k = selected ? 1.0 : 0.45;
  return {static_cast<unsigned char>(r * k), static_cast<unsigned char>(g * k), static_cast<unsigned char>(b * k)};
}

// Spearman's rank correlation of two score lists (no ties among real-valued logits): how alike the
// teacher's and the student's orderings of the views are.
double rankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
    std::vector<double> r(n);
    for (size_t k = 0; k < n; ++k) r[order[k]] = static_cast<double>(k);
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  double d2 = 0;
  for (size_t i = 0; i < n; ++i) d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
  const double nn = static_cast<double>(n);
  return 1 - 6 * d2 / (nn * (nn * nn - 1));
}

constexpr std::array<unsigned char, 3> kBothPicked{255, 255, 255}, kTeacherPicked{60, 220, 255}, kStudentPicked{255, 150, 40};

// The legend of the camera colours: the ramp from low to high confidence, for the scene's corner.
QPixmap confidenceLegend() {
  QPixmap pixmap(150, 34);
  pixmap.fill(QColor(20, 21, 24, 200));
  QPainter p(&pixmap);
  for (int x = 0; x < 130; ++x) {
    const auto c = confidenceColour(x / 129.0, true);
    p.fillRect(10 + x, 4, 1, 12, QColor(c[0], c[1], c[2]));
  }
  p.setPen(QColor(220, 220, 220));
  QFont f = p.font();
  f.setPixelSize(10);
  p.setFont(f);
  p.drawText(QRect(6, 17, 140, 14), Qt::AlignLeft, QObject::tr("low"));
  p.drawText(QRect(6, 17, 140, 14), Qt::AlignHCenter, QObject::tr("view confidence"));
  p.drawText(QRect(6, 17, 140, 14), Qt::AlignRight, QObject::tr("high"));
  return pixmap;
}
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), document_(new StudioDocument(this)),
      cloud_(std::make_unique<PointCloudLayer>()),
      rig_(std::make_unique<CameraRigLayer>()),
      truthSkeleton_(std::make_unique<SkeletonLayer>(2, 0.55)),
      fusedSkeleton_(std::make_unique<SkeletonLayer>(4, 1.0)),
      pickedSkeleton_(std::make_unique<SkeletonLayer>(3, 0.8)),
      correctedSkeleton_(std::make_unique<SkeletonLayer>(5, 1.0)),
      annotations_(new AnnotationDocument(this)),
      analysis_(new AnalysisController(this)),
      sweep_(new RecordingSweep(this)) {
  setWindowTitle(tr("HandView Studio[*]"));
  setAcceptDrops(true);

  centre_ = new QStackedWidget(this);
  auto* empty = new QLabel(tr("<h2>HandView Studio</h2><p>Open a recording or a depth image (File \u203a Open\u2026).</p>"
                              "<p style='color:gray'>HandView recordings, folders of 16-bit depth PNGs (mm) or single PNGs.<br>"
                              "The demo recording: resources/demo.</p>"),
                           centre_);
  empty->setAlignment(Qt::AlignCenter);
  empty->setObjectName("emptyState");
  sceneView_ = new VtkViewWidget(centre_);
  sceneView_->setObjectName("sceneView");
  sceneView_->setMouseTracking(true);  // hovering the cameras
  sceneView_->installEventFilter(this);
  sceneView_->renderer()->SetBackground(0.12, 0.13, 0.15);
  cloud_->addTo(sceneView_->renderer());
  rig_->addTo(sceneView_->renderer());
  rig_->setVisible(false);
  // Skeletons lie inside the hand, behind the surface points the sensor saw: they are drawn in an overlay
  // layer with its own depth buffer, over the cloud, from the same camera.
  vtkNew<vtkRenderer> overlay;
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  overlay->SetActiveCamera(sceneView_->renderer()->GetActiveCamera());
  sceneView_->renderWindow()->SetNumberOfLayers(2);
  sceneView_->renderWindow()->AddRenderer(overlay);
  truthSkeleton_->addTo(overlay);
  fusedSkeleton_->addTo(overlay);
  pickedSkeleton_->addTo(overlay);
  correctedSkeleton_->setUniformColour({255, 80, 220});
  correctedSkeleton_->addTo(overlay);
  vtkNew<vtkOutlineSource> outline;
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> cube;
  cube->SetMapper(outlineMapper);
  cube->GetProperty()->SetColor(0.9, 0.9, 0.9);
  cube->GetProperty()->LightingOff();
  cube->VisibilityOff();
  sceneView_->renderer()->AddActor(cube);
  cubeActor_ = cube;
  cubeOutline_ = outline;
  auto* legend = new QLabel(sceneView_);
  legend->setObjectName("confidenceLegend");
  legend->setPixmap(confidenceLegend());
  legend->move(8, 8);
  centre_->addWidget(empty);
  centre_->addWidget(sceneView_);
  setCentralWidget(centre_);

  createMenus();
  createDocks();
  createTimeline();
  createAnnotationDock();
  {
    // Teaching mode: the method's stages as a strip under the scene, off until asked for.
    auto* dock = new QDockWidget(tr("Pipeline (Teaching Mode)"), this);
    dock->setObjectName("pipelineDock");
    pipelineStrip_ = new PipelineStrip(dock);
    dock->setWidget(pipelineStrip_);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    splitDockWidget(findChild<QDockWidget*>("timelineDock"), dock, Qt::Vertical);  // under the timeline, full width
    dock->hide();
    QAction* teaching = dock->toggleViewAction();
    teaching->setText(tr("&Teaching Mode"));
    teaching->setShortcut(QKeySequence(tr("Ctrl+T")));
    menuBar()->findChild<QMenu*>("viewMenu")->addAction(teaching);
    connect(pipelineStrip_, &PipelineStrip::stageChosen, this, [this](int stage) {
      if (stage == PipelineStrip::Views || stage == PipelineStrip::Poses) findChild<QDockWidget*>("galleryDock")->raise();
    });
  }
  deviceLabel_ = new QLabel(cudaUsable() ? tr("Device: CUDA") : tr("Device: CPU"), this);
  statusBar()->addPermanentWidget(deviceLabel_);
  statusBar()->showMessage(tr("Ready"));

  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1200, 800);
  restoreState(settings.value("window/state").toByteArray());
  connect(document_, &StudioDocument::opened, this, &MainWindow::showDocument);
  connect(analysis_, &AnalysisController::analysisReady, this, [this](int index) {
    if (document_->isOpen() && index == document_->frameIndex()) showAnalysis();
  });
  connect(analysis_, &AnalysisController::analysisFailed, this, [this](int index, const QString& message) {
    if (document_->isOpen() && index == document_->frameIndex()) selection_->setResult(tr("<b>No estimate:</b> %1").arg(message));
  });
  connect(analysis_, &AnalysisController::busyChanged, this, [this](bool busy) {
    if (busy) statusBar()->showMessage(tr("Analysing frame %1\u2026").arg(document_->frameIndex() + 1));
    else statusBar()->clearMessage();
  });
  connect(analysis_, &AnalysisController::modelChanged, this, [this] {
    selection_->setModel(analysis_->modelDescription());
    sweep_->clear();
    updateMetrics();
    if (document_->isOpen()) showDocument();
  });
  connect(selection_, &SelectionPanel::optionsChanged, this, &MainWindow::showAnalysis);
  connect(selection_, &SelectionPanel::optionsChanged, this, &MainWindow::updateMetrics);
  connect(gallery_, &ViewGallery::viewClicked, this, &MainWindow::showAnalysis);
  analysis_->loadDefaultModel();
}

void MainWindow::createTimeline() {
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
  frameSpin_ = new QSpinBox(panel);
  frameSpin_->setObjectName("frameSpin");
  frameSpin_->setPrefix(tr("frame "));
  frameSpin_->setRange(1, 1);
  timeline_ = new TimelineWidget(panel);
  auto* analyse = new QPushButton(tr("Analyse All"), panel);
  analyse->setObjectName("analyseAll");
  auto* worst = new QPushButton(tr("Next Worst"), panel);
  worst->setObjectName("nextWorst");
  worst->setShortcut(QKeySequence(tr("Ctrl+W")));
  sweepLabel_ = new QLabel(panel);
  frameFilter_ = new QComboBox(panel);
  frameFilter_->setObjectName("frameFilter");
  frameFilter_->setToolTip(tr("Which frames the magenta ticks mark and Next Match visits"));
  auto* nextMatch = new QPushButton(tr("Next Match"), panel);
  nextMatch->setObjectName("nextMatch");
  nextMatch->setShortcut(QKeySequence(tr("Ctrl+J")));
  row->addWidget(play);
  row->addWidget(loop);
  row->addWidget(frameSpin_);
  row->addWidget(timeline_, 1);
  row->addWidget(frameFilter_);
  row->addWidget(nextMatch);
  row->addWidget(worst);
  row->addWidget(analyse);
  row->addWidget(sweepLabel_);
  dock->setWidget(panel);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  QMenu* viewMenu = menuBar()->findChild<QMenu*>("viewMenu");
  viewMenu->addAction(dock->toggleViewAction());

  auto* metricsDock = new QDockWidget(tr("Metrics"), this);
  metricsDock->setObjectName("metricsDock");
  metrics_ = new MetricsWidget(metricsDock);
  metricsDock->setWidget(metrics_);
  addDockWidget(Qt::RightDockWidgetArea, metricsDock);
  viewMenu->addAction(metricsDock->toggleViewAction());

  playTimer_ = new QTimer(this);
  playTimer_->setInterval(100);  // 10 frames/s; a frame waits for its analysis before the next
  connect(play, &QToolButton::toggled, this, [this, play](bool on) {
    play->setText(on ? tr("Pause") : tr("Play"));
    on ? playTimer_->start() : playTimer_->stop();
  });
  connect(playTimer_, &QTimer::timeout, this, [this, loop, play] {
    if (!document_->isOpen() || analysis_->busy()) return;
    int next = document_->frameIndex() + 1;
    if (next >= document_->frameCount()) {
      if (!loop->isChecked()) {
        play->setChecked(false);
        return;
      }
      next = 0;
    }
    jumpToFrame(next);
  });
  connect(frameSpin_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int value) {
    if (document_->isOpen() && value - 1 != document_->frameIndex()) jumpToFrame(value - 1);
  });
  connect(timeline_, &TimelineWidget::frameRequested, this, &MainWindow::jumpToFrame);
  connect(worst, &QPushButton::clicked, this, [this] {
    const int next = timeline_->nextWorst(document_->frameIndex());
    if (next >= 0) jumpToFrame(next);
    else statusBar()->showMessage(tr("Analyse All first: the worst frames need every frame's error."));
  });
  connect(analyse, &QPushButton::clicked, this, &MainWindow::analyseAllFrames);
  connect(frameFilter_, qOverload<int>(&QComboBox::currentIndexChanged), this, &MainWindow::updateTimelineMarks);
  connect(nextMatch, &QPushButton::clicked, this, [this] {
    const int next = timeline_->nextMarked(document_->frameIndex());
    if (next >= 0) jumpToFrame(next);
    else statusBar()->showMessage(tr("No frame matches \u201c%1\u201d.").arg(frameFilter_->currentText()));
  });
  connect(sweep_, &RecordingSweep::progress, this, [this](int done, int total) {
    sweepLabel_->setText(tr("%1/%2").arg(done).arg(total));
  });
  connect(sweep_, &RecordingSweep::finished, this, [this] {
    sweepLabel_->setText(tr("%1 analysed").arg(sweep_->done()));
    updateMetrics();
  });
}

void MainWindow::analyseAllFrames() {
  if (!document_->isOpen()) return;
  sweepLabel_->setText(tr("starting\u2026"));
  sweep_->start(analysis_->pipeline(), document_->recording());
}

void MainWindow::jumpToFrame(int index) {
  if (!document_->isOpen()) return;
  try {
    document_->showFrame(index);
  } catch (const Error& e) {
    reportError(QString::fromStdString(e.what()));
  }
}

void MainWindow::updateMetrics() {
  const SelectionOptions options = selection_->options();
  timeline_->setErrors(sweep_->frameErrors(options));
  std::vector<double> frameMax;
  const std::vector<double> joints = sweep_->jointErrors(options, &frameMax);
  const JointLayout& layout = JointLayout::byName(analysis_->bundle()->info().jointLayout);
  double mean = 0;
  for (double e : joints) mean += e / std::max<size_t>(1, joints.size());
  metrics_->setMetrics(layout, joints, frameMax,
                       joints.empty() ? QString()
                                      : tr("%1-%2 over %3 frames: mean %4 mm")
                                            .arg(QString::fromStdString(selectorName(options.selector)).toUpper())
                                            .arg(options.views)
                                            .arg(frameMax.size())
                                            .arg(mean, 0, 'f', 1));
}

void MainWindow::createAnnotationDock() {
  auto* dock = new QDockWidget(tr("Annotation"), this);
  dock->setObjectName("annotationDock");
  auto* scroll = new QScrollArea(dock);  // the panel is tall: scrolled rather than forcing a tall window
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  annotationPanel_ = new AnnotationPanel(annotations_, scroll);
  scroll->setWidget(annotationPanel_);
  dock->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  // A tab beside the metrics: the right column stays short enough for small screens.
  tabifyDockWidget(findChild<QDockWidget*>("metricsDock"), dock);
  findChild<QDockWidget*>("metricsDock")->raise();
  menuBar()->findChild<QMenu*>("viewMenu")->addAction(dock->toggleViewAction());
  auto rebuildFilter = [this] {
    const QString current = frameFilter_->currentData().toString();
    frameFilter_->blockSignals(true);
    frameFilter_->clear();
    frameFilter_->addItem(tr("All frames"), "all");
    frameFilter_->addItem(tr("Annotated"), "annotated");
    frameFilter_->addItem(tr("Flagged"), "flagged");
    frameFilter_->addItem(tr("Corrected"), "corrected");
    for (const std::string& t : annotations_->set().tagList) frameFilter_->addItem(tr("Tag: %1").arg(QString::fromStdString(t)), "tag:" + QString::fromStdString(t));
    frameFilter_->setCurrentIndex(std::max(0, frameFilter_->findData(current)));
    frameFilter_->blockSignals(false);
    updateTimelineMarks();
  };
  rebuildFilter();
  connect(annotations_, &AnnotationDocument::tagListChanged, this, rebuildFilter);
  connect(annotations_, &AnnotationDocument::frameChanged, this, [this](int frame) {
    if (frame < 0 || frame == document_->frameIndex()) updateAnnotationView();
    updateTimelineMarks();
  });
  connect(annotations_, &AnnotationDocument::modifiedChanged, this, [this](bool modified) {
    setWindowModified(modified);
  });
  connect(annotationPanel_, &AnnotationPanel::startRequested, this, &MainWindow::startCorrection);
  connect(annotationPanel_, &AnnotationPanel::placingToggled, this, [this](bool on) {
    gallery_->setPicking(on);
    firstPick_.reset();
    firstPickView_ = -1;
    if (on) annotationPanel_->setStatus(tr("Click the selected joint in one virtual view, then in another."));
  });
  connect(gallery_, &ViewGallery::jointDragged, this, &MainWindow::dragJoint);
  connect(gallery_, &ViewGallery::pointPicked, this, &MainWindow::pickPoint);
}

void MainWindow::openAnnotations() {
  const std::string layout = analysis_->bundle()->info().jointLayout;
  try {
    annotations_->open(document_->path(), document_->frameCount(), layout);
  } catch (const Error& e) {
    reportError(tr("The annotations could not be read (they start empty; the file is kept): %1").arg(QString::fromStdString(e.what())));
  }
  if (!annotations_->relocation().isEmpty()) statusBar()->showMessage(annotations_->relocation());
  if (!annotations_->set().frames().empty()) findChild<QDockWidget*>("annotationDock")->raise();  // there is something to see
  if (annotations_->recoveryAvailable()) {
    const bool recover = batch_ || QMessageBox::question(this, tr("HandView Studio"),
                                                         tr("Annotations of this recording were not saved when the studio last "
                                                            "closed. Recover them?")) == QMessageBox::Yes;
    try {
      if (recover) annotations_->recover();
      else annotations_->discardRecovery();
    } catch (const Error& e) {
      reportError(QString::fromStdString(e.what()));
    }
    if (recover) statusBar()->showMessage(tr("Recovered unsaved annotations from %1 (not saved yet)").arg(annotations_->autosavePath()));
  }
}

void MainWindow::updateTimelineMarks() {
  if (!frameFilter_ || !timeline_) return;
  const QString filter = frameFilter_->currentData().toString();
  std::vector<bool> marks(static_cast<size_t>(std::max(0, document_->frameCount())), false);
  if (filter != "all") {
    for (const auto& [index, a] : annotations_->set().frames()) {
      if (index >= static_cast<int>(marks.size())) continue;
      const bool match = filter == "annotated" || (filter == "flagged" && a.flagged) ||
                         (filter == "corrected" && a.jointsXyzMm) ||
                         (filter.startsWith("tag:") && a.tags.count(filter.mid(4).toStdString()));
      marks[static_cast<size_t>(index)] = match;
    }
  }
  timeline_->setMarks(marks);
}

QString MainWindow::boneWarnings(const Eigen::MatrixX3d& joints) const {
  // Against the frame's own ground truth when it has one in this layout, else the layout's typical hand.
  const JointLayout& layout = JointLayout::byName(annotations_->set().jointLayout);
  const DepthFrame& frame = document_->frame();
  std::vector<double> reference;
  QString against;
  if (frame.groundTruthXyzMm && frame.layoutName == layout.name) {
    for (const auto& [a, b] : layout.bones) reference.push_back((frame.groundTruthXyzMm->row(a) - frame.groundTruthXyzMm->row(b)).norm());
    against = tr("this frame's ground truth");
  } else if (layout.name == JointLayout::handView21().name) {
    const SyntheticHand typical;
    for (size_t b = 0; b < layout.bones.size(); ++b) reference.push_back(typical.boneLengthMm(static_cast<int>(b)));
    against = tr("a typical adult hand");
  } else {
    return {};
  }
  QStringList odd;
  for (size_t b = 0; b < layout.bones.size(); ++b) {
    const auto [i, j] = layout.bones[b];
    const double length = (joints.row(i) - joints.row(j)).norm();
    if (reference[b] > 1 && std::abs(length - reference[b]) > 0.25 * reference[b]) {
      odd << tr("%1\u2013%2 %3 mm (%4)")
                 .arg(QString::fromStdString(layout.jointNames[static_cast<size_t>(i)]),
                      QString::fromStdString(layout.jointNames[static_cast<size_t>(j)]))
                 .arg(length, 0, 'f', 0)
                 .arg(reference[b], 0, 'f', 0);
    }
  }
  if (odd.isEmpty()) return {};
  return tr("<b>Bone lengths off by more than 25 %</b> from %1: %2").arg(against, odd.join(", "));
}

void MainWindow::updateAnnotationView() {
  if (!annotationPanel_) return;
  if (!document_->isOpen() || !annotations_->isOpen()) {
    annotationPanel_->setFrame(-1, JointLayout::handView21());
    return;
  }
  const JointLayout& layout = JointLayout::byName(annotations_->set().jointLayout);
  const int index = document_->frameIndex();
  if (annotationPanel_->frame() != index) annotationPanel_->setFrame(index, layout);
  const FrameAnnotation& a = annotations_->frame(index);
  gallery_->setAnnotationJoints(a.jointsXyzMm);
  correctedSkeleton_->setJoints(layout, a.jointsXyzMm ? *a.jointsXyzMm : Eigen::MatrixX3d());
  if (!annotationPanel_->placing()) annotationPanel_->setStatus(a.jointsXyzMm ? boneWarnings(*a.jointsXyzMm) : QString());
  sceneView_->update();
}

void MainWindow::startCorrection(const QString& source) {
  if (!document_->isOpen()) return;
  const int index = document_->frameIndex();
  const JointLayout& layout = JointLayout::byName(annotations_->set().jointLayout);
  std::optional<Eigen::MatrixX3d> joints;
  if (source == "fused") {
    const FrameAnalysis* a = analysis_->analysis(index);
    if (!a) {
      reportError(tr("Frame %1 has no estimate yet to start from.").arg(index + 1));
      return;
    }
    joints = select(*a, selection_->options()).xyzMm;
  } else if (source == "truth") {
    const DepthFrame& frame = document_->frame();
    if (!frame.groundTruthXyzMm || frame.layoutName != layout.name) {
      reportError(tr("Frame %1 has no ground truth in the %2 layout.").arg(index + 1).arg(QString::fromStdString(layout.name)));
      return;
    }
    joints = *frame.groundTruthXyzMm;
  } else {
    if (index == 0 || !annotations_->frame(index - 1).jointsXyzMm) {
      reportError(tr("The previous frame has no corrected joints to copy."));
      return;
    }
    joints = annotations_->frame(index - 1).jointsXyzMm;
  }
  FrameAnnotation a = annotations_->frame(index);
  a.jointsXyzMm = joints;
  a.visible.assign(static_cast<size_t>(layout.jointCount()), true);
  if (source == "previous") a.visible = annotations_->frame(index - 1).visible;
  a.jointsFrom = source.toStdString();
  annotations_->change(index, a, tr("Start Correction from %1").arg(source));
}

void MainWindow::dragJoint(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished) {
  const int index = document_->frameIndex();
  const FrameAnalysis* analysis = analysis_->analysis(index);
  FrameAnnotation a = annotations_->frame(index);
  if (!analysis || !a.jointsXyzMm || !gallery_->geometry()) return;
  const ViewGeometry& geometry = *gallery_->geometry();
  Eigen::Vector3d uvd = geometry.originalXyzToCrop(view, a.jointsXyzMm->row(joint).transpose());
  uvd.head<2>() = uvCrop;
  if (annotationPanel_->snapToSurface()) {
    // The view's own z-buffer holds the surface along each pixel's ray: take the nearest measured pixel.
    const int size = HandCrop::kSize;
    const std::int32_t* depth = analysis->renderedViewsMm.data() + static_cast<size_t>(view) * size * size;
    const int u0 = static_cast<int>(std::lround(uvCrop.x())), v0 = static_cast<int>(std::lround(uvCrop.y()));
    double best = 1e9;
    for (int dv = -4; dv <= 4; ++dv) {
      for (int du = -4; du <= 4; ++du) {
        const int u = u0 + du, v = v0 + dv;
        if (u < 0 || v < 0 || u >= size || v >= size || depth[v * size + u] <= 0 || du * du + dv * dv >= best) continue;
        best = du * du + dv * dv;
        uvd.z() = analysis->crop.normalizedDepth(static_cast<float>(depth[v * size + u]));
      }
    }
  }
  a.jointsXyzMm->row(joint) = geometry.cropToOriginalXyz(view, uvd).transpose();
  const JointLayout& layout = JointLayout::byName(annotations_->set().jointLayout);
  annotations_->change(index, a, tr("Move %1").arg(QString::fromStdString(layout.jointNames[static_cast<size_t>(joint)])),
                       QString("drag:%1").arg(dragSerial_));
  annotationPanel_->selectJoint(joint);
  if (finished) ++dragSerial_;  // the next drag is its own undo step
}

void MainWindow::pickPoint(int view, const Eigen::Vector2d& uvCrop) {
  const int joint = annotationPanel_->selectedJoint();
  if (!gallery_->geometry() || joint < 0) {
    annotationPanel_->setStatus(tr("Select the joint to place in the table first."));
    return;
  }
  const Ray ray = gallery_->geometry()->viewRay(view, uvCrop);
  if (!firstPick_ || firstPickView_ == view) {
    firstPick_ = ray;
    firstPickView_ = view;
    annotationPanel_->setStatus(tr("View %1 picked. Now click the same joint in another view.").arg(view));
    return;
  }
  Eigen::Vector3d point;
  try {
    point = RayTriangulation::closestPoint({*firstPick_, ray});
  } catch (const Error& e) {
    annotationPanel_->setStatus(QString::fromStdString(e.what()));
    firstPick_.reset();
    return;
  }
  const double gap = 2 * RayTriangulation::distance(ray, point);
  const int index = document_->frameIndex();
  FrameAnnotation a = annotations_->frame(index);
  const JointLayout& layout = JointLayout::byName(annotations_->set().jointLayout);
  if (!a.jointsXyzMm) {  // placing the first joint of a frame: the others start at the estimate
    startCorrection("fused");
    a = annotations_->frame(index);
    if (!a.jointsXyzMm) return;
  }
  a.jointsXyzMm->row(joint) = point.transpose();
  annotations_->change(index, a, tr("Place %1 from Views %2 and %3")
                                     .arg(QString::fromStdString(layout.jointNames[static_cast<size_t>(joint)]))
                                     .arg(firstPickView_)
                                     .arg(view));
  firstPick_.reset();
  annotationPanel_->setPlacing(false);
  annotationPanel_->setStatus(tr("Placed %1 where the rays of views %2 and %3 meet (%4 mm apart).")
                                  .arg(QString::fromStdString(layout.jointNames[static_cast<size_t>(joint)]))
                                  .arg(firstPickView_)
                                  .arg(view)
                                  .arg(gap, 0, 'f', 1));
}

bool MainWindow::saveAnnotations() {
  if (!annotations_->isOpen()) {
    reportError(tr("Open a recording first."));
    return false;
  }
  try {
    if (annotations_->save() == AnnotationDocument::SaveResult::ChangedOnDisk) {
      const QString question = tr("%1 changed on disk since it was read. Overwrite it with these annotations?").arg(annotations_->path());
      if (batch_ || QMessageBox::question(this, tr("HandView Studio"), question) != QMessageBox::Yes) {
        reportError(tr("%1 changed on disk: not overwritten. Your edits are kept (and autosaved).").arg(annotations_->path()));
        return false;
      }
      annotations_->save(true);
    }
  } catch (const Error& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Saved annotations to %1").arg(annotations_->path()));
  return true;
}

bool MainWindow::exportVideo(const QString& path, int first, int last, double framesPerSecond) {
  if (!document_->isOpen()) {
    reportError(tr("Open a recording first."));
    return false;
  }
  first = std::clamp(first, 0, document_->frameCount() - 1);
  last = std::clamp(last, first + 1, document_->frameCount());
  QProgressDialog progress(tr("Exporting video\u2026"), tr("Cancel"), first, last, this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(batch_ ? 1000000 : 500);
  std::unique_ptr<VideoFile> video;
  try {
    for (int i = first; i < last; ++i) {
      progress.setValue(i);
      if (progress.wasCanceled()) {
        statusBar()->showMessage(tr("Video export cancelled; nothing written."));
        return false;  // the unfinished file goes with `video`
      }
      jumpToFrame(i);
      // Each frame is filmed once its analysis is on screen (or it has no hand to analyse).
      QElapsedTimer waited;
      waited.start();
      while ((analysis_->busy() || (document_->handCentreUvd() && !analysis_->analysis(i))) && waited.elapsed() < 180000) {
        QApplication::processEvents(QEventLoop::AllEvents, 50);
        QThread::msleep(10);
      }
      QApplication::processEvents();
      const QImage image = windowImage().convertToFormat(QImage::Format_RGB32);
      if (!video) video = std::make_unique<VideoFile>(path.toStdString(), image.width(), image.height(), framesPerSecond);
      video->add(image.constBits(), static_cast<int>(image.bytesPerLine()));
    }
    video->close();
  } catch (const Error& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  progress.setValue(last);
  statusBar()->showMessage(tr("Wrote %1 frames of video to %2").arg(last - first).arg(path));
  return true;
}

void MainWindow::showTeachingMode(int stage) {
  findChild<QDockWidget*>("pipelineDock")->show();
  pipelineStrip_->showStage(stage);
}

bool MainWindow::importComparison(const QString& path) {
  if (!document_->isOpen()) {
    reportError(tr("Open a recording first."));
    return false;
  }
  const RecordingSource& recording = *document_->recording();
  MetricsWidget::Comparison comparison;
  comparison.name = QFileInfo(path).completeBaseName();
  QString failure;
  // Every frame's ground truth is read (depth images included): off the GUI thread.
  QFuture<void> work = QtConcurrent::run([&] {
    try {
      const std::vector<Eigen::MatrixX3d> uvd = UvdResultFile::read(path.toStdString());
      if (static_cast<int>(uvd.size()) != recording.frameCount()) {
        throw Error(path.toStdString() + ": " + std::to_string(uvd.size()) + " lines, the recording has " +
                    std::to_string(recording.frameCount()) + " frames");
      }
      double sum = 0;
      for (int i = 0; i < recording.frameCount(); ++i) {
        const DepthFrame frame = recording.frame(i);
        if (!frame.groundTruthXyzMm) throw Error(recording.name() + ": frame " + std::to_string(i) + " has no ground truth to compare with");
        const Eigen::MatrixX3d& truth = *frame.groundTruthXyzMm;
        if (uvd[static_cast<size_t>(i)].rows() != truth.rows()) {
          throw Error(path.toStdString() + ": " + std::to_string(uvd[static_cast<size_t>(i)].rows()) + " joints per line, the ground truth has " +
                      std::to_string(truth.rows()));
        }
        Eigen::VectorXd errors(truth.rows());
        for (Eigen::Index j = 0; j < truth.rows(); ++j) {
          errors(j) = (frame.intrinsics.uvdToXyz(uvd[static_cast<size_t>(i)].row(j).transpose()) - truth.row(j).transpose()).norm();
        }
        comparison.frameMaxErrorsMm.push_back(errors.maxCoeff());
        sum += errors.mean();
      }
      comparison.meanErrorMm = sum / recording.frameCount();
    } catch (const std::exception& e) {
      failure = QString::fromStdString(e.what());
    }
  });
  while (!work.isFinished()) {
    QApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(10);
  }
  if (!failure.isEmpty()) {
    reportError(failure);
    return false;
  }
  std::vector<MetricsWidget::Comparison> all = metrics_->comparisons();
  all.push_back(std::move(comparison));
  metrics_->setComparisons(all);
  statusBar()->showMessage(tr("Imported %1: mean error %2 mm over %3 frames").arg(all.back().name).arg(all.back().meanErrorMm, 0, 'f', 2).arg(recording.frameCount()));
  return true;
}

bool MainWindow::exportCorrections(const QString& path) {
  if (!document_->isOpen()) {
    reportError(tr("Open a recording first."));
    return false;
  }
  try {
    if (path.endsWith(".txt")) annotations_->set().writeUvd(path.toStdString(), document_->recording()->intrinsics());
    else annotations_->set().writeRecording(path.toStdString(), *document_->recording());
  } catch (const Error& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1 corrected frame(s) to %2").arg(annotations_->set().correctedFrames().size()).arg(path));
  return true;
}

bool MainWindow::openModel(const QString& directory) {
  try {
    analysis_->loadModel(directory);
  } catch (const Error& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open\u2026"));
  open->setShortcut(QKeySequence::Open);
  new OpenRecordingReaction(open, this, false);
  QAction* openFolder = file->addAction(tr("Open &Folder\u2026"));
  openFolder->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
  new OpenRecordingReaction(openFolder, this, true);
  new RecentFilesReaction(file->addMenu(tr("Open &Recent")), this);
  new OpenModelReaction(file->addAction(tr("Open &Model\u2026")), this);
  file->addSeparator();
  new ExportResultsReaction(file->addAction(tr("Export Results of This &Frame\u2026")), this, false);
  new ExportResultsReaction(file->addAction(tr("Export Results of &All Frames\u2026")), this, true);
  new ImportComparisonReaction(file->addAction(tr("&Import Results for Comparison\u2026")), this);
  file->addSeparator();
  QAction* saveAnnotations = file->addAction(tr("Save &Annotations"));
  saveAnnotations->setShortcut(QKeySequence::Save);
  new SaveAnnotationsReaction(saveAnnotations, this);
  new ExportCorrectionsReaction(file->addAction(tr("Export &Corrected Joints\u2026")), this);
  file->addSeparator();
  QAction* screenshot = file->addAction(tr("Export &Screenshot\u2026"));
  screenshot->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
  new ExportScreenshotReaction(screenshot, this);
  new ExportVideoReaction(file->addAction(tr("Export &Video\u2026")), this);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = annotations_->undoStack()->createUndoAction(edit, tr("&Undo"));
  undo->setShortcuts(QKeySequence::Undo);
  QAction* redo = annotations_->undoStack()->createRedoAction(edit, tr("&Redo"));
  redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("viewMenu");
  QAction* reset = view->addAction(tr("&Reset Camera"));
  reset->setShortcut(QKeySequence(tr("Ctrl+R")));
  connect(reset, &QAction::triggered, sceneView_, &VtkViewWidget::resetCamera);
  QAction* original = view->addAction(tr("&Original Camera"));
  original->setShortcut(QKeySequence(tr("Ctrl+0")));
  connect(original, &QAction::triggered, this, &MainWindow::lookThroughOriginalCamera);
  QAction* through = view->addAction(tr("Look &Through Picked View"));
  through->setShortcut(QKeySequence(tr("Ctrl+L")));
  through->setToolTip(tr("Click a view in the gallery first"));
  connect(through, &QAction::triggered, this, [this] {
    if (gallery_->pickedView() >= 0) lookThroughVirtualCamera(gallery_->pickedView());
    else statusBar()->showMessage(tr("Pick a view in the Virtual Views gallery first."));
  });
  view->addSeparator();
  // Which skeletons the scene draws; remembered between sessions.
  QMenu* skeletons = view->addMenu(tr("&Skeletons"));
  const std::array<std::pair<QString, SkeletonLayer*>, 4> layers = {{{tr("&Ground Truth"), truthSkeleton_.get()},
                                                                     {tr("&Fused Estimate"), fusedSkeleton_.get()},
                                                                     {tr("&Picked View's Estimate"), pickedSkeleton_.get()},
                                                                     {tr("&Corrected Joints"), correctedSkeleton_.get()}}};
  const char* keys[] = {"truth", "fused", "picked", "corrected"};
  for (size_t i = 0; i < layers.size(); ++i) {
    QAction* toggle = skeletons->addAction(layers[i].first);
    toggle->setObjectName(QString("show_%1").arg(keys[i]));
    toggle->setCheckable(true);
    const QString key = QString("scene/show_%1").arg(keys[i]);
    toggle->setChecked(QSettings().value(key, true).toBool());
    layers[i].second->setVisible(toggle->isChecked());
    connect(toggle, &QAction::toggled, this, [this, layer = layers[i].second, key](bool on) {
      layer->setVisible(on);
      QSettings().setValue(key, on);
      sceneView_->update();
    });
  }
  view->addSeparator();
  QAction* next = view->addAction(tr("&Next Frame"));
  next->setShortcut(QKeySequence(Qt::Key_PageDown));
  QAction* previous = view->addAction(tr("&Previous Frame"));
  previous->setShortcut(QKeySequence(Qt::Key_PageUp));
  auto step = [this](int delta) {
    if (!document_->isOpen()) return;
    try {
      document_->showFrame(document_->frameIndex() + delta);
    } catch (const Error& e) {
      reportError(QString::fromStdString(e.what()));
    }
  };
  connect(next, &QAction::triggered, this, [step] { step(1); });
  connect(previous, &QAction::triggered, this, [step] { step(-1); });
  view->addSeparator();
  new LanguageMenuReaction(view->addMenu(tr("&Language")), this);
  view->addSeparator();

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  new AboutReaction(help->addAction(tr("&About HandView Studio")), this);
}

void MainWindow::createDocks() {
  auto* dock = new QDockWidget(tr("Frame"), this);
  dock->setObjectName("frameDock");
  frameInfo_ = new QLabel(tr("No recording open."), dock);
  frameInfo_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  frameInfo_->setMargin(8);
  frameInfo_->setWordWrap(true);
  dock->setWidget(frameInfo_);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  QMenu* viewMenu = menuBar()->findChild<QMenu*>("viewMenu");
  viewMenu->addAction(dock->toggleViewAction());

  auto* selectionDock = new QDockWidget(tr("Selection"), this);
  selectionDock->setObjectName("selectionDock");
  selection_ = new SelectionPanel(selectionDock);
  selectionDock->setWidget(selection_);
  addDockWidget(Qt::RightDockWidgetArea, selectionDock);
  viewMenu->addAction(selectionDock->toggleViewAction());

  auto* galleryDock = new QDockWidget(tr("Virtual Views"), this);
  galleryDock->setObjectName("galleryDock");
  gallery_ = new ViewGallery(galleryDock);
  galleryDock->setWidget(gallery_);
  addDockWidget(Qt::LeftDockWidgetArea, galleryDock);
  viewMenu->addAction(galleryDock->toggleViewAction());
}

bool MainWindow::openRecording(const QString& path) {
  try {
    document_->open(path);
  } catch (const Error& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  RecentFilesReaction::remember(path);
  return true;
}

bool MainWindow::exportResults(const QString& path, bool allFrames) {
  if (!document_->isOpen()) {
    reportError(tr("Open a recording first."));
    return false;
  }
  RecordingAnalyzerOptions options;
  options.selection = selection_->options();
  options.fullAnalysis = true;
  const std::shared_ptr<const Pipeline> pipeline = analysis_->pipeline();
  const RecordingSource& recording = *document_->recording();
  const int first = allFrames ? 0 : document_->frameIndex();
  const int last = allFrames ? recording.frameCount() : first + 1;
  std::atomic<bool> cancel{false};
  std::atomic<int> done{0};
  QString failure;
  QFuture<void> work = QtConcurrent::run([&] {
    try {
      RecordingAnalyzer analyzer(*pipeline, recording, options);
      FrameResults results = analyzer.header();
      for (int i = first; i < last && !cancel; ++i, ++done) results.frames.push_back(analyzer.analyze(i));
      if (!cancel) results.write(path.toStdString());
    } catch (const std::exception& e) {
      failure = QString::fromStdString(e.what());
    }
  });
  QProgressDialog progress(tr("Exporting results\u2026"), tr("Cancel"), 0, last - first, this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(batch_ ? 1000000 : 500);
  while (!work.isFinished()) {
    progress.setValue(done);
    if (progress.wasCanceled()) cancel = true;
    QApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(20);
  }
  progress.setValue(last - first);
  if (!failure.isEmpty()) {
    reportError(failure);
    return false;
  }
  if (cancel) {
    statusBar()->showMessage(tr("Export cancelled; nothing written."));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1 frame(s) of results to %2").arg(last - first).arg(path));
  return true;
}

void MainWindow::reportError(const QString& message) {
  statusBar()->showMessage(message);
  if (batch_) {
    std::fprintf(stderr, "handview-studio: %s\n", message.toLocal8Bit().constData());
  } else {
    QMessageBox::warning(this, tr("HandView Studio"), message);
  }
}

void MainWindow::showDocument() {
  const DepthFrame& frame = document_->frame();
  cloud_->setDepthFrame(frame);
  const auto& centre = document_->handCentreUvd();
  if (centre) {
    const Eigen::Vector3d c = frame.intrinsics.uvdToXyz(*centre);
    const double h = document_->cubeMm() / 2;
    cubeOutline_->SetBounds(c.x() - h, c.x() + h, c.y() - h, c.y() + h, c.z() - h, c.z() + h);
    cubeActor_->VisibilityOn();
    // The 25 virtual cameras around the hand; the original camera's view (12) in white. Confidences
    // colour them once a model analyses the frame.
    std::vector<std::array<unsigned char, 3>> colours(VirtualCameraRig::kGridViews, {120, 170, 230});
    colours[VirtualCameraRig::kOriginalView] = {255, 255, 255};
    rig_->setRig(VirtualCameraRig::grid25(), c, colours, 0.07 * c.norm());
    rig_->setVisible(true);
    analysis_->request(document_->frameIndex(), frame, *centre);
  } else {
    cubeActor_->VisibilityOff();
    rig_->setVisible(false);
  }
  if (frame.groundTruthXyzMm) {
    truthSkeleton_->setJoints(JointLayout::byName(frame.layoutName), *frame.groundTruthXyzMm);
  } else {
    truthSkeleton_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  }
  fusedSkeleton_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  pickedSkeleton_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  gallery_->clear();
  pipelineStrip_->setFrame(&frame, nullptr, nullptr, {});
  if (!analysis_->analysis(document_->frameIndex())) selection_->setResult(centre ? tr("Analysing\u2026") : tr("No hand to analyse."));
  // The original camera: at the origin, looking along +z with y pointing down the image.
  vtkCamera* camera = sceneView_->renderer()->GetActiveCamera();
  camera->SetPosition(0, 0, 0);
  camera->SetFocalPoint(0, 0, 1);
  camera->SetViewUp(0, -1, 0);
  sceneView_->resetCamera();
  if (centre) {
    // A three-quarter view of the hand and its cameras: straight from the original camera they hide it.
    camera->SetFocalPoint(frame.intrinsics.uvdToXyz(*centre).data());
    camera->Azimuth(40);
    camera->Elevation(-25);
    camera->Dolly(2.4);  // the rig spans the sphere; the hand is what the eye should land on
    camera->OrthogonalizeViewUp();
    sceneView_->renderer()->ResetCameraClippingRange();
  }
  centre_->setCurrentWidget(sceneView_);
  if (timelinePath_ != document_->path()) {  // another recording: a fresh timeline
    timelinePath_ = document_->path();
    sweep_->clear();
    timeline_->setFrameCount(document_->frameCount());
    frameSpin_->setRange(1, std::max(1, document_->frameCount()));
    metrics_->setComparisons({});  // they were another recording's
    updateMetrics();
    openAnnotations();
  }
  updateAnnotationView();
  timeline_->setCurrent(document_->frameIndex());
  frameSpin_->blockSignals(true);
  frameSpin_->setValue(document_->frameIndex() + 1);
  frameSpin_->blockSignals(false);
  setWindowTitle(tr("%1[*] \u2014 HandView Studio").arg(QString::fromStdString(frame.name)));
  frameInfo_->setText(tr("<b>%1</b><br>frame %8 of %9 (PgUp/PgDn)<br>%2 \u00d7 %3 pixels<br>camera fx %4, fy %5<br>"
                          "%6 points<br>%7")
                          .arg(QString::fromStdString(frame.name))
                          .arg(frame.width())
                          .arg(frame.height())
                          .arg(frame.intrinsics.fx)
                          .arg(frame.intrinsics.fy)
                          .arg(cloud_->pointCount())
                          .arg(document_->handStatus())
                          .arg(document_->frameIndex() + 1)
                          .arg(document_->frameCount()));
  statusBar()->showMessage(tr("Opened %1").arg(document_->path()));
}


void MainWindow::showAnalysis() {
  if (!document_->isOpen()) return;
  const FrameAnalysis* a = analysis_->analysis(document_->frameIndex());
  if (!a) return;
  const ModelBundle& bundle = *analysis_->bundle();
  const JointLayout& layout = JointLayout::byName(bundle.info().jointLayout);
  const SelectionOptions options = selection_->options();
  Estimate estimate;
  try {
    estimate = select(*a, options);
  } catch (const Error& e) {
    selection_->setResult(tr("<b>%1</b>").arg(QString::fromStdString(e.what())));
    return;
  }
  // The active confidences: the student's when it selects, the teacher's otherwise, softmax over all 25.
  const std::vector<double>& logits =
      options.selector == Selector::Student && !a->studentLogits.empty() ? a->studentLogits : a->teacherLogits;
  std::vector<int> all(logits.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const std::vector<double> confidence = softmaxOver(logits, all);
  const double best = *std::max_element(confidence.begin(), confidence.end());
  std::vector<std::array<unsigned char, 3>> colours;
  for (size_t v = 0; v < confidence.size(); ++v) {
    const bool selected = std::find(estimate.views.begin(), estimate.views.end(), static_cast<int>(v)) != estimate.views.end();
    colours.push_back(confidenceColour(confidence[v] / best, selected));
  }
  if (selection_->compareMode() && !a->studentLogits.empty()) {
    // Both top-N on the rig at once: the cameras both pick white, the teacher's alone cyan, the student's orange.
    SelectionOptions teacher = options, student = options;
    teacher.selector = Selector::Teacher;
    student.selector = Selector::Student;
    const std::vector<int> t = select(*a, teacher).views, s = select(*a, student).views;
    for (size_t v = 0; v < colours.size(); ++v) {
      const bool byTeacher = std::count(t.begin(), t.end(), static_cast<int>(v)) > 0;
      const bool byStudent = std::count(s.begin(), s.end(), static_cast<int>(v)) > 0;
      if (byTeacher && byStudent) colours[v] = kBothPicked;
      else if (byTeacher) colours[v] = kTeacherPicked;
      else if (byStudent) colours[v] = kStudentPicked;
      else colours[v] = confidenceColour(confidence[v] / best, false);
    }
  }
  rig_->setRig(VirtualCameraRig::grid25(), a->crop.centreXyzMm, colours, 0.07 * a->crop.centreXyzMm.norm());
  fusedSkeleton_->setJoints(layout, estimate.xyzMm);
  const int picked = gallery_->pickedView();
  pickedSkeleton_->setJoints(layout, picked >= 0 ? a->views[static_cast<size_t>(picked)].xyzMm : Eigen::MatrixX3d());

  deviceLabel_->setText(tr("Device: %1 \u00b7 analysis %2 ms").arg(cudaUsable() ? "CUDA" : "CPU").arg(a->timings.totalMs(), 0, 'f', 0));
  const DepthFrame& frame = document_->frame();
  std::optional<Eigen::MatrixX3d> truth;
  if (frame.groundTruthXyzMm && frame.layoutName == bundle.info().jointLayout) truth = *frame.groundTruthXyzMm;
  gallery_->setAnalysis(*a, layout, estimate, confidence, truth);
  pipelineStrip_->setFrame(&frame, a, &estimate, confidence);

  QStringList chosen;
  for (size_t k = 0; k < estimate.views.size(); ++k) {
    chosen << tr("%1 (%2%)").arg(estimate.views[k]).arg(100 * estimate.weights[k], 0, 'f', 0);
  }
  QString text = tr("<b>%1-%2</b>: views %3").arg(QString::fromStdString(selectorName(options.selector)).toUpper())
                     .arg(options.views).arg(chosen.join(", "));
  if (truth) text += tr("<br>Fused error: <b>%1 mm</b>").arg((estimate.xyzMm - *truth).rowwise().norm().mean(), 0, 'f', 1);
  if (!a->studentLogits.empty()) {
    // Compare teacher and student at the same N: how many views they share, and both errors.
    SelectionOptions teacher = options, student = options;
    teacher.selector = Selector::Teacher;
    student.selector = Selector::Student;
    const Estimate t = select(*a, teacher), s = select(*a, student);
    int overlap = 0;
    for (int v : t.views) overlap += std::count(s.views.begin(), s.views.end(), v) > 0;
    text += tr("<br>Teacher vs student: %1 of %2 views shared, rank correlation of the 25 confidences %3")
                .arg(overlap)
                .arg(options.views)
                .arg(rankCorrelation(a->teacherLogits, a->studentLogits), 0, 'f', 2);
    if (truth) {
      text += tr(" (errors %1 / %2 mm)")
                  .arg((t.xyzMm - *truth).rowwise().norm().mean(), 0, 'f', 1)
                  .arg((s.xyzMm - *truth).rowwise().norm().mean(), 0, 'f', 1);
    }
  }
  if (picked >= 0) text += tr("<br>Picked view %1 shown in 3D").arg(picked);
  selection_->setResult(text);
  updateAnnotationView();
  sceneView_->update();
}

QImage MainWindow::windowImage() { return grab().toImage(); }

QImage MainWindow::sceneImage() { return sceneView_->grabImage(); }

void MainWindow::lookThroughOriginalCamera() { lookThroughVirtualCamera(VirtualCameraRig::kOriginalView); }

void MainWindow::lookThroughVirtualCamera(int view) {
  if (!document_->isOpen() || !document_->handCentreUvd()) return;
  // p_virtual = R (p - c) + c: the virtual camera sits at R^T (0 - c) + c with up R^T (-e_y).
  const Eigen::Vector3d c = document_->frame().intrinsics.uvdToXyz(*document_->handCentreUvd());
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  const Eigen::Vector3d position = CameraRigLayer::cameraCentre(rig, view, c);
  const Eigen::Vector3d up = rig.rotation(view).transpose() * Eigen::Vector3d(0, -1, 0);
  vtkCamera* camera = sceneView_->renderer()->GetActiveCamera();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(c.data());
  camera->SetViewUp(up.data());
  // The original camera's vertical field of view, so that the scene looks as the depth image does.
  camera->SetViewAngle(2 * std::atan(document_->frame().height() / (2 * document_->frame().intrinsics.fy)) * 180 / 3.14159265358979);
  sceneView_->renderer()->ResetCameraClippingRange();
  sceneView_->update();
  statusBar()->showMessage(view == VirtualCameraRig::kOriginalView ? tr("Looking through the original camera")
                                                                   : tr("Looking through virtual camera %1").arg(view));
}

int MainWindow::sceneCameraAt(const QPoint& point) const {
  if (!document_->isOpen() || !document_->handCentreUvd()) return -1;
  const Eigen::Vector3d c = document_->frame().intrinsics.uvdToXyz(*document_->handCentreUvd());
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  vtkRenderer* renderer = sceneView_->renderer();
  const double ratio = sceneView_->devicePixelRatioF();
  int best = -1;
  double bestDistance = 14;  // screen pixels
  for (int v = 0; v < rig.size(); ++v) {
    const Eigen::Vector3d position = CameraRigLayer::cameraCentre(rig, v, c);
    renderer->SetWorldPoint(position.x(), position.y(), position.z(), 1.0);
    renderer->WorldToDisplay();
    double display[3];
    renderer->GetDisplayPoint(display);
    if (display[2] < 0 || display[2] > 1) continue;  // behind the eye or clipped
    const double x = display[0] / ratio, y = sceneView_->height() - display[1] / ratio;
    const double d = std::hypot(x - point.x(), y - point.y());
    if (d < bestDistance) bestDistance = d, best = v;
  }
  return best;
}

QString MainWindow::cameraDescription(int view) const {
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  QString text = tr("<b>View %1</b>: elevation %2\u00b0, azimuth %3\u00b0")
                     .arg(view)
                     .arg(rig.elevationRad(view) * 180 / 3.14159265358979, 0, 'f', 0)
                     .arg(rig.azimuthRad(view) * 180 / 3.14159265358979, 0, 'f', 0);
  if (const FrameAnalysis* a = analysis_->analysis(document_->frameIndex())) {
    const SelectionOptions options = selection_->options();
    const std::vector<double>& logits =
        options.selector == Selector::Student && !a->studentLogits.empty() ? a->studentLogits : a->teacherLogits;
    std::vector<int> all(logits.size());
    std::iota(all.begin(), all.end(), 0);
    text += tr("<br>confidence %1%").arg(100 * softmaxOver(logits, all)[static_cast<size_t>(view)], 0, 'f', 1);
    const DepthFrame& frame = document_->frame();
    if (frame.groundTruthXyzMm && frame.layoutName == analysis_->bundle()->info().jointLayout) {
      text += tr(", error %1 mm").arg((a->views[static_cast<size_t>(view)].xyzMm - *frame.groundTruthXyzMm).rowwise().norm().mean(), 0, 'f', 1);
    }
  }
  return text;
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched == sceneView_) {
    if (event->type() == QEvent::MouseButtonPress) {
      scenePress_ = static_cast<QMouseEvent*>(event)->position().toPoint();
    } else if (event->type() == QEvent::MouseButtonRelease) {
      const QPoint at = static_cast<QMouseEvent*>(event)->position().toPoint();
      const int view = (at - scenePress_).manhattanLength() <= 3 ? sceneCameraAt(at) : -1;
      if (view >= 0) {  // a click, not a drag, on a camera: pick it as a click in the gallery would
        gallery_->setPickedView(view);
        showAnalysis();
      }
    } else if (event->type() == QEvent::MouseMove && static_cast<QMouseEvent*>(event)->buttons() == Qt::NoButton) {
      const QPoint at = static_cast<QMouseEvent*>(event)->position().toPoint();
      const int view = sceneCameraAt(at);
      if (view >= 0) QToolTip::showText(sceneView_->mapToGlobal(at), cameraDescription(view), sceneView_);
      else QToolTip::hideText();
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() && event->mimeData()->urls().first().isLocalFile()) {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = event->mimeData()->urls().first().toLocalFile();
  event->acceptProposedAction();
  if (QFileInfo(path).isDir() && QFileInfo::exists(path + "/model.json")) openModel(path);
  else openRecording(path);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (annotations_->isModified()) {
    if (batch_) {
      std::fprintf(stderr, "handview-studio: unsaved annotations kept in %s\n", annotations_->autosavePath().toLocal8Bit().constData());
      try {
        annotations_->set().write(annotations_->autosavePath().toStdString());
      } catch (const Error& e) {
        std::fprintf(stderr, "handview-studio: %s\n", e.what());
      }
    } else {
      const auto answer = QMessageBox::question(this, tr("HandView Studio"), tr("Save the changed annotations?"),
                                                QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
      if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !saveAnnotations())) {
        event->ignore();
        return;
      }
      if (answer == QMessageBox::Discard) annotations_->discardRecovery();
    }
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

}  // namespace hv::studio
