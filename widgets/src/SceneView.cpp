// The studio's 3D scene.
#include "hv/widgets/SceneView.h"

#include "hv/widgets/CameraRigLayer.h"
#include "hv/core/JointLayout.h"
#include "hv/widgets/PointCloudLayer.h"
#include "hv/widgets/SkeletonLayer.h"
#include "hv/core/TeacherStudentComparison.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmap>
#include <QToolTip>
#include <algorithm>
#include <array>
#include <cmath>

namespace hv::widgets {

namespace {
constexpr double kPi = 3.14159265358979;

// Confidence (0..1 of the largest) -> a ramp from dim blue to warm yellow; unselected views darkened.
std::array<unsigned char, 3> confidenceColour(double t, bool selected) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = 40 + t * 215, g = 70 + t * 150, b = 140 - t * 90;
  const double k = selected ? 1.0 : 0.45;
  return {static_cast<unsigned char>(r * k), static_cast<unsigned char>(g * k), static_cast<unsigned char>(b * k)};
}

constexpr std::array<unsigned char, 3> kBothPicked{255, 255, 255}, kTeacherPicked{60, 220, 255},
    kStudentPicked{255, 150, 40};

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
  p.drawText(QRect(6, 17, 140, 14), Qt::AlignLeft, SceneView::tr("low"));
  p.drawText(QRect(6, 17, 140, 14), Qt::AlignHCenter, SceneView::tr("view confidence"));
  p.drawText(QRect(6, 17, 140, 14), Qt::AlignRight, SceneView::tr("high"));
  return pixmap;
}

double cameraSize(const Eigen::Vector3d& centreXyzMm) { return 0.07 * centreXyzMm.norm(); }
}  // namespace

SceneView::SceneView(StudioDocument* document, QWidget* parent)
    : VtkViewWidget(parent),
      document_(document),
      cloud_(std::make_unique<PointCloudLayer>()),
      rig_(std::make_unique<CameraRigLayer>()),
      truth_(std::make_unique<SkeletonLayer>(2, 0.55)),
      fused_(std::make_unique<SkeletonLayer>(4, 1.0)),
      picked_(std::make_unique<SkeletonLayer>(3, 0.8)),
      corrected_(std::make_unique<SkeletonLayer>(5, 1.0)) {
  setObjectName("sceneView");
  setMouseTracking(true);  // hovering the cameras
  renderer()->SetBackground(0.12, 0.13, 0.15);
  cloud_->addTo(renderer());
  rig_->addTo(renderer());
  rig_->setVisible(false);
  // Skeletons lie inside the hand, behind the surface points the sensor saw: they are drawn in an overlay
  // layer with its own depth buffer, over the cloud, from the same camera.
  vtkNew<vtkRenderer> overlay;
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  overlay->SetActiveCamera(renderer()->GetActiveCamera());
  renderWindow()->SetNumberOfLayers(2);
  renderWindow()->AddRenderer(overlay);
  truth_->addTo(overlay);
  fused_->addTo(overlay);
  picked_->addTo(overlay);
  corrected_->setUniformColour({255, 80, 220});
  corrected_->addTo(overlay);
  vtkNew<vtkOutlineSource> outline;
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> cube;
  cube->SetMapper(outlineMapper);
  cube->GetProperty()->SetColor(0.9, 0.9, 0.9);
  cube->GetProperty()->LightingOff();
  cube->VisibilityOff();
  renderer()->AddActor(cube);
  cubeActor_ = cube;
  cubeOutline_ = outline;
  auto* legend = new QLabel(this);
  legend->setObjectName("confidenceLegend");
  legend->setPixmap(confidenceLegend());
  legend->move(8, 8);

  connect(document_, &StudioDocument::frameChanged, this, &SceneView::showFrame);
  connect(document_, &StudioDocument::analysisReady, this, [this](int index) {
    if (index == document_->frameIndex()) showAnalysis();
  });
  connect(document_, &StudioDocument::selectionChanged, this, &SceneView::showAnalysis);
  connect(document_->annotations(), &AnnotationDocument::frameChanged, this, [this](int frame) {
    if (frame < 0 || frame == document_->frameIndex()) showCorrection();
  });
}

SceneView::~SceneView() = default;

int SceneView::pointCount() const { return cloud_->pointCount(); }

void SceneView::setSkeletonVisible(Skeleton skeleton, bool visible) {
  SkeletonLayer* layers[] = {truth_.get(), fused_.get(), picked_.get(), corrected_.get()};
  layers[static_cast<int>(skeleton)]->setVisible(visible);
  update();
}

void SceneView::showFrame() {
  const DepthFrame& frame = document_->frame();
  cloud_->setDepthFrame(frame);
  // The crop cube and the cameras are where the analysis put them: hidden until it has.
  cubeActor_->VisibilityOff();
  rig_->setVisible(false);
  if (frame.groundTruthXyzMm)
    truth_->setJoints(JointLayout::byName(frame.layoutName), *frame.groundTruthXyzMm);
  else
    truth_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  fused_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  picked_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  cameraPlaced_ = false;
  placeCamera();
  showCorrection();
  showAnalysis();  // at once when the frame's analysis is kept
}

void SceneView::placeCamera() {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (cameraPlaced_) return;
  // The original camera (at the origin, looking along +z with y pointing down the image), fitted to the
  // cloud and, once analysed, the rig.
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(0, 0, 0);
  camera->SetFocalPoint(0, 0, 1);
  camera->SetViewUp(0, -1, 0);
  resetCamera();
  if (!a) return;
  cameraPlaced_ = true;
  // A three-quarter view of the hand and its cameras: straight from the original camera they hide it.
  camera->SetFocalPoint(a->crop.centreXyzMm.data());
  camera->Azimuth(40);
  camera->Elevation(-25);
  camera->Dolly(2.4);  // the rig spans the sphere; the hand is what the eye should land on
  camera->OrthogonalizeViewUp();
  renderer()->ResetCameraClippingRange();
}

void SceneView::showAnalysis() {
  if (!document_->isOpen()) return;
  const FrameAnalysis* a = document_->currentAnalysis();
  const std::optional<Estimate> estimate = document_->currentEstimate();
  if (!a || !estimate) {
    update();
    return;
  }
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const double h = a->crop.cubeMm.x() / 2;
  cubeOutline_->SetBounds(c.x() - h, c.x() + h, c.y() - h, c.y() + h, c.z() - a->crop.cubeMm.z() / 2,
                          c.z() + a->crop.cubeMm.z() / 2);
  cubeActor_->VisibilityOn();
  const SelectionOptions& options = document_->selectionOptions();
  const std::vector<double> confidence = StudioDocument::confidences(*a, options);
  const double best = *std::max_element(confidence.begin(), confidence.end());
  std::vector<std::array<unsigned char, 3>> colours;
  for (size_t v = 0; v < confidence.size(); ++v) {
    const bool selected = std::count(estimate->views.begin(), estimate->views.end(), static_cast<int>(v)) > 0;
    colours.push_back(confidenceColour(confidence[v] / best, selected));
  }
  const std::optional<TeacherStudentComparison> comparison =
      document_->compareMode() ? TeacherStudentComparison::of(*a, options) : std::nullopt;
  if (comparison) {
    // Both top-N on the rig at once: the cameras both pick white, the teacher's alone cyan, the student's orange.
    const std::vector<int>& t = comparison->teacher.views;
    const std::vector<int>& s = comparison->student.views;
    for (size_t v = 0; v < colours.size(); ++v) {
      const bool byTeacher = std::count(t.begin(), t.end(), static_cast<int>(v)) > 0;
      const bool byStudent = std::count(s.begin(), s.end(), static_cast<int>(v)) > 0;
      if (byTeacher && byStudent)
        colours[v] = kBothPicked;
      else if (byTeacher)
        colours[v] = kTeacherPicked;
      else if (byStudent)
        colours[v] = kStudentPicked;
      else
        colours[v] = confidenceColour(confidence[v] / best, false);
    }
  }
  rig_->setRig(VirtualCameraRig::grid25(), c, colours, cameraSize(c));
  rig_->setVisible(true);
  const JointLayout& layout = JointLayout::byName(document_->bundle().info().jointLayout);
  fused_->setJoints(layout, estimate->xyzMm);
  const int picked = document_->pickedView();
  picked_->setJoints(layout, picked >= 0 ? a->views[static_cast<size_t>(picked)].xyzMm : Eigen::MatrixX3d());
  placeCamera();
  update();
}

void SceneView::showCorrection() {
  const AnnotationDocument* annotations = document_->annotations();
  if (!document_->isOpen() || !annotations->isOpen()) {
    corrected_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  } else {
    const FrameAnnotation& a = annotations->frame(document_->frameIndex());
    corrected_->setJoints(JointLayout::byName(annotations->set().jointLayout),
                          a.jointsXyzMm ? *a.jointsXyzMm : Eigen::MatrixX3d());
  }
  update();
}

void SceneView::lookThroughOriginalCamera() { lookThroughVirtualCamera(VirtualCameraRig::kOriginalView); }

void SceneView::lookThroughVirtualCamera(int view) {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a) return;
  // p_virtual = R (p - c) + c: the virtual camera sits at R^T (0 - c) + c with up R^T (-e_y).
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  const Eigen::Vector3d position = CameraRigLayer::cameraCentre(rig, view, c);
  const Eigen::Vector3d up = rig.rotation(view).transpose() * Eigen::Vector3d(0, -1, 0);
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(c.data());
  camera->SetViewUp(up.data());
  // The original camera's vertical field of view, so that the scene looks as the depth image does.
  const DepthFrame& frame = document_->frame();
  camera->SetViewAngle(2 * std::atan(frame.height() / (2 * frame.intrinsics.fy)) * 180 / kPi);
  renderer()->ResetCameraClippingRange();
  update();
  emit message(view == VirtualCameraRig::kOriginalView ? tr("Looking through the original camera")
                                                       : tr("Looking through virtual camera %1").arg(view));
}

int SceneView::cameraAt(const QPoint& point) const {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a) return -1;
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  const double ratio = devicePixelRatioF();
  int best = -1;
  double bestDistance = 14;  // screen pixels
  for (int v = 0; v < rig.size(); ++v) {
    const Eigen::Vector3d position = CameraRigLayer::cameraCentre(rig, v, a->crop.centreXyzMm);
    renderer()->SetWorldPoint(position.x(), position.y(), position.z(), 1.0);
    renderer()->WorldToDisplay();
    double display[3];
    renderer()->GetDisplayPoint(display);
    if (display[2] < 0 || display[2] > 1) continue;  // behind the eye or clipped
    const double x = display[0] / ratio, y = height() - display[1] / ratio;
    const double d = std::hypot(x - point.x(), y - point.y());
    if (d < bestDistance) bestDistance = d, best = v;
  }
  return best;
}

QString SceneView::cameraDescription(int view) const {
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  QString text = tr("<b>View %1</b>: elevation %2\u00b0, azimuth %3\u00b0")
                     .arg(view)
                     .arg(rig.elevationRad(view) * 180 / kPi, 0, 'f', 0)
                     .arg(rig.azimuthRad(view) * 180 / kPi, 0, 'f', 0);
  if (const FrameAnalysis* a = document_->currentAnalysis()) {
    const std::vector<double> confidence = StudioDocument::confidences(*a, document_->selectionOptions());
    text += tr("<br>confidence %1%").arg(100 * confidence[static_cast<size_t>(view)], 0, 'f', 1);
    if (const std::optional<Eigen::MatrixX3d> truth = document_->groundTruth()) {
      text += tr(", error %1 mm")
                  .arg((a->views[static_cast<size_t>(view)].xyzMm - *truth).rowwise().norm().mean(), 0, 'f', 1);
    }
  }
  return text;
}

void SceneView::mousePressEvent(QMouseEvent* event) {
  press_ = event->position().toPoint();
  VtkViewWidget::mousePressEvent(event);
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  VtkViewWidget::mouseReleaseEvent(event);
  const QPoint at = event->position().toPoint();
  const int view = (at - press_).manhattanLength() <= 3 ? cameraAt(at) : -1;
  if (view >= 0) document_->setPickedView(view);  // a click, not a drag, on a camera: as a click in the gallery
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  VtkViewWidget::mouseMoveEvent(event);
  if (event->buttons() != Qt::NoButton) return;
  const QPoint at = event->position().toPoint();
  const int view = cameraAt(at);
  if (view >= 0)
    QToolTip::showText(mapToGlobal(at), cameraDescription(view), this);
  else
    QToolTip::hideText();
}

}  // namespace hv::widgets
