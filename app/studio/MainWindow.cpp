// Main window layout and the scene it shows for the open document.
#include "MainWindow.h"

#include "Reactions.h"
#include "StudioDocument.h"
#include "hv/CameraRigLayer.h"
#include "hv/Error.h"
#include "hv/PointCloudLayer.h"
#include "hv/Version.h"
#include "hv/VtkViewWidget.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>
#include <cstdio>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace hv::studio {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), document_(new StudioDocument(this)),
      cloud_(std::make_unique<PointCloudLayer>()),
      rig_(std::make_unique<CameraRigLayer>()) {
  setWindowTitle(tr("HandView Studio"));
  setAcceptDrops(false);

  centre_ = new QStackedWidget(this);
  auto* empty = new QLabel(tr("<h2>HandView Studio</h2><p>Open a recording or a depth image (File \u203a Open\u2026).</p>"
                              "<p style='color:gray'>HandView recordings, folders of 16-bit depth PNGs (mm) or single PNGs.<br>"
                              "The demo recording: resources/demo.</p>"),
                           centre_);
  empty->setAlignment(Qt::AlignCenter);
  empty->setObjectName("emptyState");
  sceneView_ = new VtkViewWidget(centre_);
  sceneView_->setObjectName("sceneView");
  sceneView_->renderer()->SetBackground(0.12, 0.13, 0.15);
  cloud_->addTo(sceneView_->renderer());
  rig_->addTo(sceneView_->renderer());
  rig_->setVisible(false);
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
  centre_->addWidget(empty);
  centre_->addWidget(sceneView_);
  setCentralWidget(centre_);

  createMenus();
  createDocks();
  deviceLabel_ = new QLabel(cudaUsable() ? tr("Device: CUDA") : tr("Device: CPU"), this);
  statusBar()->addPermanentWidget(deviceLabel_);
  statusBar()->showMessage(tr("Ready"));

  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1200, 800);
  restoreState(settings.value("window/state").toByteArray());
  connect(document_, &StudioDocument::opened, this, &MainWindow::showDocument);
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
  file->addSeparator();
  QAction* screenshot = file->addAction(tr("Export &Screenshot\u2026"));
  screenshot->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
  new ExportScreenshotReaction(screenshot, this);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("viewMenu");
  QAction* reset = view->addAction(tr("&Reset Camera"));
  reset->setShortcut(QKeySequence(tr("Ctrl+R")));
  connect(reset, &QAction::triggered, sceneView_, &VtkViewWidget::resetCamera);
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
  menuBar()->findChild<QMenu*>("viewMenu")->addAction(dock->toggleViewAction());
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
  } else {
    cubeActor_->VisibilityOff();
    rig_->setVisible(false);
  }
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
    camera->Dolly(1.8);  // the rig spans the sphere; the hand is what the eye should land on
    camera->OrthogonalizeViewUp();
    sceneView_->renderer()->ResetCameraClippingRange();
  }
  centre_->setCurrentWidget(sceneView_);
  setWindowTitle(tr("%1 \u2014 HandView Studio").arg(QString::fromStdString(frame.name)));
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

QImage MainWindow::windowImage() { return grab().toImage(); }

QImage MainWindow::sceneImage() { return sceneView_->grabImage(); }

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

}  // namespace hv::studio
