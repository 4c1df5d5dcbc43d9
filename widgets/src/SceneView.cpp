// The studio's 3D scene.
#include "hv/widgets/SceneView.h"

#include "hv/core/JointLayout.h"
#include "hv/core/TeacherStudentComparison.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/CameraRigLayer.h"
#include "hv/widgets/ConfidenceColorMap.h"
#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/PointCloudLayer.h"
#include "hv/widgets/SceneOverlayImage.h"
#include "hv/widgets/SkeletonLayer.h"
#include "hv/widgets/SkeletonStyle.h"
#include "hv/widgets/StudioDocument.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <Eigen/Geometry>
#include <QEasingCurve>
#include <QFontInfo>
#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QSettings>
#include <QTimer>
#include <QToolTip>
#include <QVariantAnimation>
#include <algorithm>
#include <array>
#include <cmath>

namespace hv::widgets {

namespace {
constexpr double kPi = 3.14159265358979;
constexpr std::array<unsigned char, 3> kBackground{31, 33, 38};
using Rgb = std::array<unsigned char, 3>;

constexpr Rgb kBothPicked{255, 255, 255}, kTeacherPicked{60, 220, 255}, kStudentPicked{255, 150, 40},
    kUncoloured{130, 138, 150};

// `rgb` moved `keep` of the way from the background: how the views that are not selected recede.
Rgb faded(const Rgb& rgb, double keep) {
  Rgb out{};
  for (int k = 0; k < 3; ++k)
    out[k] = static_cast<unsigned char>(std::lround(kBackground[k] + keep * (rgb[k] - kBackground[k])));
  return out;
}

bool contains(const std::vector<int>& views, int v) { return std::find(views.begin(), views.end(), v) != views.end(); }

// The overview's direction (from the hand towards the eye, original camera frame: x right, y down, z
// away from the camera): from the right, above, and on the cameras' side, so that the cap shows as a
// curved sheet whose rays converge on the hand.
const Eigen::Vector3d kOverviewDirection = Eigen::Vector3d(1.0, -0.65, -0.55).normalized();
const Eigen::Vector3d kUp(0, -1, 0);

struct LegendRow {
  enum Kind { Swatch, Line, FingerLine, SquareJointLine } kind;
  Rgb rgb;
  double widthPx;
  QString text;
};

// The legend: the confidence ramp (unless `ramp` is empty) and one row per colour the scene uses.
QImage paintLegend(const QString& ramp, const std::vector<LegendRow>& rows, QFont font, double scale) {
  font.setPixelSize(std::max(9, int(std::lround(12 * scale))));
  const QFontMetrics metrics(font);
  const int pad = int(std::lround(8 * scale)), lineH = metrics.height(), gap = int(std::lround(4 * scale));
  const int sampleW = int(std::lround(26 * scale)), rampW = int(std::lround(150 * scale)),
            rampH = int(std::lround(10 * scale));
  int textW = rampW;
  for (const LegendRow& row : rows) textW = std::max(textW, sampleW + gap + metrics.horizontalAdvance(row.text));
  if (!ramp.isEmpty()) textW = std::max(textW, metrics.horizontalAdvance(ramp));
  const int height = 2 * pad + (ramp.isEmpty() ? 0 : lineH + rampH + lineH + gap) + int(rows.size()) * (lineH + gap) -
                     (rows.empty() ? 0 : gap);
  QImage image(textW + 2 * pad, std::max(height, 2 * pad), QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(16, 17, 20, 215));
  p.drawRoundedRect(QRectF(image.rect()), 5 * scale, 5 * scale);
  p.setFont(font);
  int y = pad;
  if (!ramp.isEmpty()) {
    p.setPen(QColor(235, 235, 235));
    p.drawText(QRect(pad, y, textW, lineH), Qt::AlignLeft | Qt::AlignVCenter, ramp);
    y += lineH;
    p.drawImage(QRect(pad, y, rampW, rampH), ConfidenceColorMap::legendImage(rampW, rampH));
    y += rampH;
    p.setPen(QColor(200, 200, 200));
    p.drawText(QRect(pad, y, rampW, lineH), Qt::AlignLeft | Qt::AlignVCenter, ConfidenceColorMap::lowLabel());
    p.drawText(QRect(pad, y, rampW, lineH), Qt::AlignRight | Qt::AlignVCenter, ConfidenceColorMap::highLabel());
    y += lineH + gap;
  }
  for (const LegendRow& row : rows) {
    const QRect sample(pad, y, sampleW, lineH);
    const QColor colour(row.rgb[0], row.rgb[1], row.rgb[2]);
    if (row.kind == LegendRow::Swatch) {
      p.setPen(QPen(colour.lighter(130), 1));
      p.setBrush(colour);
      const int s = int(lineH * 0.7);
      p.drawRect(QRect(sample.center() - QPoint(s / 2, s / 2), QSize(s, s)));
    } else if (row.kind == LegendRow::Line || row.kind == LegendRow::SquareJointLine) {
      p.setPen(QPen(colour, std::max(1.0, row.widthPx * scale), Qt::SolidLine, Qt::RoundCap));
      p.drawLine(sample.left() + 2, sample.center().y(), sample.right() - 2, sample.center().y());
      if (row.kind == LegendRow::SquareJointLine) {
        // The joints' squares at both ends, as the scene draws them.
        const int s = std::max(4, int(std::lround(lineH * 0.45)));
        p.setPen(Qt::NoPen);
        p.setBrush(colour);
        for (const int x : {sample.left() + 2, sample.right() - 2 - s})
          p.drawRect(QRect(x, sample.center().y() - s / 2, s, s));
      }
    } else {  // the fused skeleton's finger palette, one stretch per finger
      const Finger fingers[] = {Finger::Thumb, Finger::Index, Finger::Middle, Finger::Ring, Finger::Little};
      const double w = (sample.width() - 4) / 5.0;
      for (int f = 0; f < 5; ++f) {
        const auto c = fingerColour(fingers[f]);
        p.setPen(QPen(QColor(c[0], c[1], c[2]), std::max(1.0, row.widthPx * scale), Qt::SolidLine, Qt::FlatCap));
        p.drawLine(QPointF(sample.left() + 2 + f * w, sample.center().y()),
                   QPointF(sample.left() + 2 + (f + 1) * w, sample.center().y()));
      }
    }
    p.setPen(QColor(225, 225, 225));
    p.drawText(QRect(pad + sampleW + gap, y, textW - sampleW - gap, lineH), Qt::AlignLeft | Qt::AlignVCenter, row.text);
    y += lineH + gap;
  }
  return image;
}

// A selected camera's label: its index and fusion weight on a dark tag.
QImage paintLabel(const QString& text, const Rgb& accent, QFont font, double scale) {
  font.setPixelSize(std::max(9, int(std::lround(12 * scale))));
  font.setBold(true);
  const QFontMetrics metrics(font);
  const int padX = int(std::lround(5 * scale)), padY = int(std::lround(2 * scale));
  QImage image(metrics.horizontalAdvance(text) + 2 * padX, metrics.height() + 2 * padY,
               QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(accent[0], accent[1], accent[2]), std::max(1.0, scale)));
  p.setBrush(QColor(12, 13, 16, 225));
  p.drawRoundedRect(QRectF(image.rect()).adjusted(0.5, 0.5, -0.5, -0.5), 3 * scale, 3 * scale);
  p.setFont(font);
  p.setPen(QColor(250, 250, 250));
  p.drawText(image.rect(), Qt::AlignCenter, text);
  return image;
}

}  // namespace

SceneView::SceneView(StudioDocument* document, QWidget* parent)
    : VtkViewWidget(parent),
      document_(document),
      cloud_(std::make_unique<PointCloudLayer>()),
      rig_(std::make_unique<CameraRigLayer>()),
      truth_(std::make_unique<SkeletonLayer>(skeletonStyle(SkeletonRole::Truth))),
      fused_(std::make_unique<SkeletonLayer>(skeletonStyle(SkeletonRole::Fused))),
      picked_(std::make_unique<SkeletonLayer>(skeletonStyle(SkeletonRole::Picked))),
      corrected_(std::make_unique<SkeletonLayer>(skeletonStyle(SkeletonRole::Corrected))),
      secondRun_(std::make_unique<SkeletonLayer>(skeletonStyle(SkeletonRole::SecondRun))),
      legend_(std::make_unique<SceneOverlayImage>()),
      animation_(new QVariantAnimation(this)),
      orbit_(new QTimer(this)) {
  setObjectName("sceneView");
  setMouseTracking(true);  // hovering the cameras
  animationMs_ = QSettings().value("scene/cameraAnimationMs", 400).toInt();
  renderer()->SetBackground(kBackground[0] / 255.0, kBackground[1] / 255.0, kBackground[2] / 255.0);
  cloud_->addTo(renderer());
  rig_->addTo(renderer());
  rig_->setVisible(false);
  // Skeletons lie inside the hand, behind the surface points the sensor saw: they are drawn in overlay
  // layers with their own depth buffers, over the cloud, from the same camera: the bones' dark outlines
  // first, then the bones over every outline (an outline is a wider tube, nearer the eye than its bone).
  // The labels and the legend go in the top layer too, over everything.
  vtkNew<vtkRenderer> outlines, overlay;
  for (vtkRenderer* layer : {outlines.Get(), overlay.Get()}) {
    layer->SetLayer(layer == overlay ? 2 : 1);
    layer->InteractiveOff();
    layer->SetActiveCamera(renderer()->GetActiveCamera());
  }
  renderWindow()->SetNumberOfLayers(3);
  renderWindow()->AddRenderer(outlines);
  renderWindow()->AddRenderer(overlay);
  overlay_ = overlay;
  // Drawn in this order: the picked view's and the ground truth over the two fused estimates, the
  // corrections on top.
  for (SkeletonLayer* layer : {fused_.get(), secondRun_.get(), truth_.get(), picked_.get(), corrected_.get()})
    layer->addTo(overlay, outlines);
  for (int v = 0; v < VirtualCameraRig::kGridViews; ++v) {
    labels_.push_back(std::make_unique<SceneOverlayImage>());
    labels_.back()->addTo(overlay);
  }
  labelKeys_.resize(labels_.size());
  labelLift_.assign(labels_.size(), 0.0);
  legend_->addTo(overlay);
  vtkNew<vtkOutlineSource> outline;
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> cube;
  cube->SetMapper(outlineMapper);
  cube->GetProperty()->SetColor(0.75, 0.75, 0.78);
  cube->GetProperty()->LightingOff();
  cube->VisibilityOff();
  renderer()->AddActor(cube);
  cubeActor_ = cube;
  cubeOutline_ = outline;

  animation_->setStartValue(0.0);
  animation_->setEndValue(1.0);
  animation_->setEasingCurve(QEasingCurve::InOutCubic);
  orbit_->setInterval(33);
  connect(orbit_, &QTimer::timeout, this, [this] {
    // The cloud turning about the hand centre, a full turn in about 20 s.
    renderer()->GetActiveCamera()->Azimuth(0.6);
    renderer()->ResetCameraClippingRange();
    update();
  });

  connect(document_, &StudioDocument::recordingOpened, this, [this] { cameraPlaced_ = false; });
  connect(document_, &StudioDocument::frameChanged, this, &SceneView::showFrame);
  connect(document_, &StudioDocument::analysisReady, this, [this](int index) {
    if (index == document_->frameIndex()) showAnalysis();
  });
  connect(document_, &StudioDocument::selectionChanged, this, &SceneView::showAnalysis);
  connect(document_, &StudioDocument::secondRunChanged, this, &SceneView::showAnalysis);
  connect(document_->annotations(), &AnnotationDocument::frameChanged, this, [this](int frame) {
    if (frame < 0 || frame == document_->frameIndex()) showCorrection();
  });
  showLegend();
}

SceneView::~SceneView() = default;

int SceneView::pointCount() const { return cloud_->pointCount(); }

double SceneView::labelLift() const { return 6 * pixelScale(); }

std::optional<Eigen::Vector2d> SceneView::displayPoint(const Eigen::Vector3d& xyz) const {
  renderer()->SetWorldPoint(xyz.x(), xyz.y(), xyz.z(), 1.0);
  renderer()->WorldToDisplay();
  double display[3];
  renderer()->GetDisplayPoint(display);
  if (display[2] < 0 || display[2] > 1) return std::nullopt;  // behind the eye or clipped
  return Eigen::Vector2d(display[0], display[1]);
}

void SceneView::arrangeLabels() {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a || labelled_.empty()) return;
  // Neighbouring cameras' labels land on one another from many directions: each label keeps its camera's
  // column and rises just above any label lower on the screen that it would cover.
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  struct Item {
    int view;
    Eigen::Vector3d anchor;
    Eigen::Vector2d at;  // display pixels, y up
  };
  std::vector<Item> items;
  for (int v : labelled_) {
    const Eigen::Vector3d anchor = CameraRigLayer::cameraCentre(rig, v, a->crop.centreXyzMm);
    if (const std::optional<Eigen::Vector2d> at = displayPoint(anchor)) items.push_back({v, anchor, *at});
  }
  std::sort(items.begin(), items.end(), [](const Item& x, const Item& y) { return x.at.y() < y.at.y(); });
  const double gap = 2 * pixelScale();
  std::vector<QRectF> placed;  // x right, y up: top() is the lower edge
  QRectF legend;
  if (const QRect r = legendRect(); !r.isEmpty())
    legend = QRectF(r.left(), renderWindow()->GetSize()[1] - r.bottom() - 1, r.width(), r.height());
  for (const Item& item : items) {
    const QSizeF size = labels_[size_t(item.view)]->size();
    double lift = labelLift();
    for (size_t guard = 0; guard <= placed.size(); ++guard) {
      const QRectF rect(item.at.x() - size.width() / 2, item.at.y() + lift, size.width(), size.height());
      const auto hit = std::find_if(placed.begin(), placed.end(), [&](const QRectF& r) { return r.intersects(rect); });
      if (hit == placed.end()) break;
      lift = hit->bottom() + gap - item.at.y();
    }
    // The legend in the top-left corner is not covered: a label that would lie on it goes below it.
    if (legend.intersects(QRectF(item.at.x() - size.width() / 2, item.at.y() + lift, size.width(), size.height())))
      lift = legend.top() - gap - size.height() - item.at.y();
    placed.emplace_back(item.at.x() - size.width() / 2, item.at.y() + lift, size.width(), size.height());
    if (lift != labelLift_[size_t(item.view)]) {
      labels_[size_t(item.view)]->setAnchor(item.anchor, lift);
      labelLift_[size_t(item.view)] = lift;
    }
  }
}

QString SceneView::labelText(int view) const {
  return contains(labelled_, view) ? labelKeys_[size_t(view)].section('|', 0, 0) : QString();
}

QRect SceneView::labelRect(int view) const {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a || !contains(labelled_, view)) return {};
  const std::optional<Eigen::Vector2d> at =
      displayPoint(CameraRigLayer::cameraCentre(VirtualCameraRig::grid25(), view, a->crop.centreXyzMm));
  if (!at) return {};
  const QSize size = labels_[size_t(view)]->size();
  const double top = renderWindow()->GetSize()[1] - (at->y() + labelLift_[size_t(view)] + size.height());
  return QRect(int(std::lround(at->x() - size.width() / 2.0)), int(std::lround(top)), size.width(), size.height());
}

void SceneView::paintGL() {
  arrangeLabels();
  VtkViewWidget::paintGL();
}
int SceneView::drawnPointCount() const { return cloud_->drawnPointCount(); }
std::vector<int> SceneView::labelledViews() const { return labelled_; }
double SceneView::pixelScale() const { return devicePixelRatioF(); }
// The legend and the labels are drawn for 12 px type: they grow with the widget's font (presenter mode's
// larger type) as well as with the device pixel ratio.
double SceneView::textScale() const { return pixelScale() * std::max(9, QFontInfo(font()).pixelSize()) / 12.0; }

void SceneView::changeEvent(QEvent* event) {
  VtkViewWidget::changeEvent(event);
  if (event->type() != QEvent::FontChange) return;
  showAnalysis();
  showLegend();
  update();
}

QRect SceneView::legendRect() const {
  if (!legend_->isVisible()) return {};
  const int margin = int(std::lround(8 * pixelScale()));
  return QRect(QPoint(margin, margin), legend_->size());
}

std::array<SkeletonLayer*, 5> SceneView::skeletonLayers() const {
  return {truth_.get(), fused_.get(), picked_.get(), corrected_.get(), secondRun_.get()};
}

void SceneView::setSkeletonVisible(Skeleton skeleton, bool visible) {
  skeletonLayers()[static_cast<size_t>(skeleton)]->setVisible(visible);
  showLegend();
  update();
}

bool SceneView::isSkeletonShown(Skeleton skeleton) const {
  return skeletonLayers()[static_cast<size_t>(skeleton)]->isVisible();
}

void SceneView::setCameraAnimationMs(int ms) { animationMs_ = std::max(0, ms); }
bool SceneView::isCameraMoving() const {
  return animation_->state() == QAbstractAnimation::Running || orbit_->isActive();
}

void SceneView::setCameraLabelsVisible(bool visible) {
  labelsWanted_ = visible;
  showAnalysis();
}

void SceneView::setHideOutsideCrop(bool hide) {
  hideOutside_ = hide;
  updateCloudEmphasis();
  update();
}

void SceneView::updateCloudEmphasis() {
  const FrameAnalysis* a = document_->currentAnalysis();
  // The depth image stage shows the whole frame as the sensor saw it.
  if (!a || stage_ == PipelineStrip::Depth) {
    cloud_->setEmphasisBox(std::nullopt, PointCloudLayer::Outside::Dim, kBackground);
    return;
  }
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const Eigen::Vector3d h = a->crop.cubeMm / 2;
  cloud_->setEmphasisBox(
      std::array<double, 6>{c.x() - h.x(), c.x() + h.x(), c.y() - h.y(), c.y() + h.y(), c.z() - h.z(), c.z() + h.z()},
      hideOutside_ ? PointCloudLayer::Outside::Hide : PointCloudLayer::Outside::Dim, kBackground);
}

void SceneView::showFrame() {
  const DepthFrame& frame = document_->frame();
  cloud_->setDepthFrame(frame);
  // The crop cube and the cameras are where the analysis put them: hidden until it has.
  cubeActor_->VisibilityOff();
  rig_->setVisible(false);
  for (auto& label : labels_) label->setVisible(false);
  labelled_.clear();
  if (frame.groundTruthXyzMm)
    truth_->setJoints(JointLayout::byName(frame.layoutName), *frame.groundTruthXyzMm);
  else
    truth_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  fused_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  picked_->setJoints(JointLayout::handView21(), Eigen::MatrixX3d());
  placeInitialCamera();
  showCorrection();
  showAnalysis();  // at once when the frame's analysis is kept
}

void SceneView::placeInitialCamera() {
  // Once per recording: the overview as soon as there is a rig to show, the original camera fitted to
  // the cloud until then. After it the camera is the user's, whatever the frame.
  if (cameraPlaced_) return;
  if (document_->currentAnalysis()) {
    if (const std::optional<Pose> pose = viewpointPose(Viewpoint::Overview)) {
      stopCameraMotion();
      applyPose(*pose);
      autoPose_ = currentPose();
      cameraPlaced_ = true;
    }
    return;
  }
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(0, 0, 0);
  camera->SetFocalPoint(0, 0, 1);
  camera->SetViewUp(0, -1, 0);
  camera->SetViewAngle(30);
  renderer()->ResetCamera();
  renderer()->ResetCameraClippingRange();
  autoPose_ = currentPose();
}

bool SceneView::cameraIsAutomatic() const {
  if (!autoPose_) return false;
  if (isCameraMoving()) return true;  // on its way to the pose the scene chose (moveTo forgets it otherwise)
  const Pose now = currentPose();
  const double tolerance = 1e-6 * (1 + (autoPose_->position - autoPose_->focal).norm());
  return (now.position - autoPose_->position).norm() < tolerance && (now.focal - autoPose_->focal).norm() < tolerance &&
         (now.up.normalized() - autoPose_->up.normalized()).norm() < 1e-6 &&
         std::abs(now.viewAngleDeg - autoPose_->viewAngleDeg) < 1e-9;
}

void SceneView::showSecondRun() {
  // The second run's answer needs only its own analysis of the frame, not ours.
  const std::optional<Estimate> second = document_->isOpen() ? document_->secondRunEstimate() : std::nullopt;
  secondRun_->setJoints(JointLayout::byName(document_->bundle().info().jointLayout),
                        second ? second->xyzMm : Eigen::MatrixX3d());
}

void SceneView::showAnalysis() {
  if (!document_->isOpen()) return;
  showSecondRun();
  const FrameAnalysis* a = document_->currentAnalysis();
  const std::optional<Estimate> estimate = document_->currentEstimate();
  if (!a || !estimate) {
    showLegend();
    update();
    return;
  }
  const bool teaching = stage_ >= 0;
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const Eigen::Vector3d h = a->crop.cubeMm / 2;
  cubeOutline_->SetBounds(c.x() - h.x(), c.x() + h.x(), c.y() - h.y(), c.y() + h.y(), c.z() - h.z(), c.z() + h.z());
  cubeActor_->SetVisibility(!teaching || stage_ >= PipelineStrip::Crop);
  updateCloudEmphasis();

  const SelectionOptions& options = document_->selectionOptions();
  const std::vector<double> confidence = StudioDocument::confidences(*a, options);
  const auto [lo, hi] = std::minmax_element(confidence.begin(), confidence.end());
  const double range = *hi - *lo;
  auto mapped = [&](int v) { return ConfidenceColorMap::rgb(range > 0 ? (confidence[size_t(v)] - *lo) / range : 1.0); };
  const int views = static_cast<int>(confidence.size());
  std::vector<Rgb> colours(size_t(views), kUncoloured);
  std::vector<bool> emphasised(size_t(views), false);
  std::vector<int> labelled;
  const std::optional<TeacherStudentComparison> comparison =
      document_->compareMode() && !teaching ? TeacherStudentComparison::of(*a, options) : std::nullopt;
  const bool coloured = !teaching || stage_ >= PipelineStrip::Confidences;
  const bool selection = !teaching || stage_ >= PipelineStrip::TopN;
  for (int v = 0; v < views; ++v) {
    if (comparison) {
      // Both top-N on the rig at once: the cameras both pick white, the teacher's alone cyan, the student's orange.
      const bool byTeacher = contains(comparison->teacher.views, v), byStudent = contains(comparison->student.views, v);
      colours[size_t(v)] = byTeacher && byStudent ? kBothPicked
                           : byTeacher            ? kTeacherPicked
                           : byStudent            ? kStudentPicked
                                                  : faded(mapped(v), 0.6);
      emphasised[size_t(v)] = byTeacher || byStudent;
      continue;
    }
    if (!coloured) continue;
    const bool selected = selection && contains(estimate->views, v);
    // The selected views in full colour; the others recede (further in the teaching stage that is about it).
    colours[size_t(v)] =
        !selection || selected ? mapped(v) : faded(mapped(v), stage_ >= PipelineStrip::TopN ? 0.45 : 0.6);
    emphasised[size_t(v)] = selected;
    if (selected) labelled.push_back(v);
  }
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  rig_->setPixelScale(pixelScale());
  rig_->setRig(rig, c, colours, CameraRigLayer::glyphSizeMm(c), emphasised, throughView_);
  rig_->setVisible(!teaching || stage_ >= PipelineStrip::Cameras);

  // The selected cameras' labels: index and fusion weight, over the camera, in its colour's frame.
  labelled_.clear();
  for (auto& label : labels_) label->setVisible(false);
  for (size_t i = 0; labelsWanted_ && i < labelled.size() && i < estimate->weights.size(); ++i) {
    const int v = labelled[i];
    const size_t rank = size_t(std::find(estimate->views.begin(), estimate->views.end(), v) - estimate->views.begin());
    SceneOverlayImage& label = *labels_[size_t(v)];
    // A weight that rounds to 0 % still counts in the fusion (at N = 25 most do): "<1%", not "0%".
    const double percent = 100 * estimate->weights[rank];
    const QString text =
        percent < 0.5 ? tr("%1 \u00b7 <1%").arg(v) : tr("%1 \u00b7 %2%").arg(v).arg(percent, 0, 'f', 0);
    const Rgb accent = mapped(v);
    const QString key = QString("%1|%2,%3,%4|%5|%6")
                            .arg(text)
                            .arg(accent[0])
                            .arg(accent[1])
                            .arg(accent[2])
                            .arg(textScale())
                            .arg(font().key());
    if (key != labelKeys_[size_t(v)]) {
      label.setImage(paintLabel(text, accent, font(), textScale()));
      labelKeys_[size_t(v)] = key;
    }
    label.setAnchor(CameraRigLayer::cameraCentre(rig, v, c), labelLift());
    labelLift_[size_t(v)] = labelLift();
    label.setVisible(true);
    labelled_.push_back(v);
  }

  const JointLayout& layout = JointLayout::byName(document_->bundle().info().jointLayout);
  fused_->setJoints(layout, estimate->xyzMm);
  int picked = document_->pickedView();
  if (teaching && stage_ == PipelineStrip::Poses && picked < 0 && !estimate->views.empty())
    picked = estimate->views.front();
  picked_->setJoints(layout, picked >= 0 ? a->views[static_cast<size_t>(picked)].xyzMm : Eigen::MatrixX3d());
  showLegend();
  if (stagePending_ && !applyingStage_) {
    stagePending_ = false;
    applyingStage_ = true;
    showTeachingStage(stage_);
    applyingStage_ = false;
    return;
  }
  placeInitialCamera();                    // after the legend: the overview leaves room for it
  renderer()->ResetCameraClippingRange();  // the rig's glyphs change: none may fall before the near plane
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
  showLegend();
  update();
}

void SceneView::showLegend() {
  const double scale = pixelScale();
  for (SkeletonLayer* layer : skeletonLayers()) layer->setPixelScale(scale);
  const bool analysed = document_->isOpen() && document_->currentAnalysis() != nullptr;
  const bool teaching = stage_ >= 0;
  std::vector<LegendRow> rows;
  QString ramp;
  if (analysed && (!teaching || stage_ >= PipelineStrip::Confidences)) {
    ramp = ConfidenceColorMap::title();
    if (document_->compareMode() && !teaching) {
      rows.push_back({LegendRow::Swatch, kBothPicked, 0, tr("picked by both networks")});
      rows.push_back({LegendRow::Swatch, kTeacherPicked, 0, tr("picked by the teacher only")});
      rows.push_back({LegendRow::Swatch, kStudentPicked, 0, tr("picked by the student only")});
    } else if (!teaching || stage_ >= PipelineStrip::TopN) {
      rows.push_back({LegendRow::Swatch, {255, 255, 255}, 0, tr("selected view (index \u00b7 weight)")});
    }
  }
  for (const SkeletonLayer* layer : skeletonLayers()) {
    if (!layer->isVisible()) continue;
    const SkeletonStyle& style = layer->style();
    rows.push_back({style.perFinger      ? LegendRow::FingerLine
                    : style.squareJoints ? LegendRow::SquareJointLine
                                         : LegendRow::Line,
                    style.rgb, std::max<double>(style.lineWidthPx, 2.0), style.name()});
  }
  if (ramp.isEmpty() && rows.empty()) {
    legend_->setVisible(false);
    return;
  }
  // A frame step asks for the legend several times and mostly gets the one it shows: painted again (and
  // its texture sent again) only when what it says changes.
  QString key = QString("%1|%2|%3|").arg(ramp).arg(textScale()).arg(font().key());
  for (const LegendRow& row : rows)
    key += QString("%1,%2,%3,%4,%5,%6;")
               .arg(row.kind)
               .arg(row.rgb[0])
               .arg(row.rgb[1])
               .arg(row.rgb[2])
               .arg(row.widthPx)
               .arg(row.text);
  if (key != legendKey_) {
    legend_->setImage(paintLegend(ramp, rows, font(), textScale()));
    legendKey_ = key;
  }
  const int margin = int(std::lround(8 * scale));
  legend_->setTopLeft(margin, margin, renderWindow()->GetSize()[1]);
  legend_->setVisible(true);
}

void SceneView::resizeGL(int width, int height) {
  // The framing the scene chose depends on the picture's shape: the first show after a recording opened
  // (its analysis from the cache, before the widget had its size) and every resize frame it again, until
  // the user moves the camera.
  const bool automatic = cameraIsAutomatic();
  VtkViewWidget::resizeGL(width, height);
  showLegend();
  if (!automatic) return;
  if (const std::optional<Pose> pose =
          document_->currentAnalysis() ? viewpointPose(Viewpoint::Overview) : std::nullopt) {
    stopCameraMotion();  // a flight to the overview framed for the old shape
    applyPose(*pose);
    autoPose_ = currentPose();
  } else if (!cameraPlaced_) {
    placeInitialCamera();
  }
}

// --- the camera ---------------------------------------------------------------------------------------

SceneView::Pose SceneView::currentPose() const {
  vtkCamera* camera = renderer()->GetActiveCamera();
  Pose pose;
  camera->GetPosition(pose.position.data());
  camera->GetFocalPoint(pose.focal.data());
  camera->GetViewUp(pose.up.data());
  pose.viewAngleDeg = camera->GetViewAngle();
  return pose;
}

void SceneView::applyPose(const Pose& pose) {
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(pose.position.data());
  camera->SetFocalPoint(pose.focal.data());
  camera->SetViewUp(pose.up.data());
  camera->SetViewAngle(pose.viewAngleDeg);
  camera->OrthogonalizeViewUp();
  renderer()->ResetCameraClippingRange();
  emit cameraChanged();
  update();
}

void SceneView::stopCameraMotion() {
  animation_->stop();
  animation_->disconnect(this);
  orbit_->stop();
}

void SceneView::moveTo(const Pose& target, int ms, int throughView) {
  stopCameraMotion();
  autoPose_.reset();
  // From inside its own frustum glyph the eye would see nothing but its faces.
  if (throughView != throughView_) {
    throughView_ = throughView;
    showAnalysis();
  }
  if (ms <= 0 || !isVisible()) {
    applyPose(target);
    return;
  }
  // The eye swings around the focal point (its direction turned on the sphere, its distance scaled) while
  // the focal point slides: the scene stays in view all the way, as a camera on a crane would move.
  const Pose start = currentPose();
  const Eigen::Vector3d from = start.position - start.focal, to = target.position - target.focal;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(from, to);
  animation_->setDuration(ms);
  connect(animation_, &QVariantAnimation::valueChanged, this, [=](const QVariant& value) {
    const double t = value.toDouble();
    Pose pose;
    pose.focal = (1 - t) * start.focal + t * target.focal;
    const double distance = std::exp((1 - t) * std::log(from.norm()) + t * std::log(to.norm()));
    pose.position = pose.focal + distance * (Eigen::Quaterniond::Identity().slerp(t, turn) * from.normalized());
    pose.up = ((1 - t) * start.up + t * target.up).normalized();
    if (!pose.up.allFinite() || pose.up.norm() < 0.5) pose.up = target.up;
    pose.viewAngleDeg = (1 - t) * start.viewAngleDeg + t * target.viewAngleDeg;
    applyPose(pose);
  });
  connect(animation_, &QVariantAnimation::finished, this, [this, target] { applyPose(target); });
  animation_->start();
}

SceneView::Pose SceneView::framing(const Eigen::Vector3d& towardsEye, const Eigen::Vector3d& upHint,
                                   const std::vector<Eigen::Vector3d>& points, double viewAngleDeg) const {
  const Eigen::Vector3d back = towardsEye.normalized();
  Eigen::Vector3d up = upHint - upHint.dot(back) * back;
  if (up.norm() < 1e-6) up = back.unitOrthogonal();
  up.normalize();
  const Eigen::Vector3d right = (-back).cross(up);
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Eigen::Vector3d& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // The focal point where the points' silhouette is centred: their bounds in the view's own axes.
  double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
  const Eigen::Vector3d middle = (lo + hi) / 2;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d o = p - middle;
    minX = std::min(minX, o.dot(right)), maxX = std::max(maxX, o.dot(right));
    minY = std::min(minY, o.dot(up)), maxY = std::max(maxY, o.dot(up));
  }
  const Eigen::Vector3d focal = middle + (minX + maxX) / 2 * right + (minY + maxY) / 2 * up;
  // The legend covers the top of the picture: the points go in the part below it.
  const double legendShare =
      std::clamp(legendReserve() / std::max(1.0, double(renderWindow()->GetSize()[1])), 0.0, 0.4);
  const double aspect = std::max(0.2, double(std::max(1, width())) / std::max(1, height()));
  const double margin = 0.92;  // of the half-height: the labels need room at the edges
  const double tanFull = std::tan(viewAngleDeg * kPi / 360);
  const double tanV = tanFull * margin * (1 - legendShare), tanH = tanFull * margin * aspect;
  double distance = 1;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d o = p - focal;
    const double z = o.dot(back);
    distance = std::max({distance, z + std::abs(o.dot(right)) / tanH, z + std::abs(o.dot(up)) / tanV});
  }
  const Eigen::Vector3d lift = legendShare * distance * tanFull * up;
  return Pose{focal + distance * back + lift, focal + lift, up, viewAngleDeg};
}

double SceneView::legendReserve() const {
  // Device pixels from the top: the legend's height and its margin when it shows the confidences.
  if (!legend_->isVisible()) return 0;
  return legend_->size().height() + 16 * pixelScale();
}

std::vector<Eigen::Vector3d> SceneView::cubeCorners() const {
  std::vector<Eigen::Vector3d> corners;
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a) return corners;
  const Eigen::Vector3d h = a->crop.cubeMm / 2;
  for (int k = 0; k < 8; ++k)
    corners.push_back(a->crop.centreXyzMm +
                      Eigen::Vector3d(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  return corners;
}

std::vector<Eigen::Vector3d> SceneView::rigAndHandPoints() const {
  std::vector<Eigen::Vector3d> points = cubeCorners();
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a) return points;
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const double size = CameraRigLayer::glyphSizeMm(c);
  for (int v = 0; v < rig.size(); ++v) {
    const Eigen::Vector3d apex = CameraRigLayer::cameraCentre(rig, v, c);
    points.push_back(apex);
    // The frustum's far corners (its axis alone let the rim of a camera at the edge leave the picture), and
    // a label's height above the apex.
    for (const Eigen::Vector3d& corner : CameraRigLayer::frustumCorners(rig, v, c, size)) points.push_back(corner);
    points.push_back(apex + 0.4 * size * kUp);
  }
  return points;
}

std::optional<SceneView::Pose> SceneView::virtualCameraPose(int view) const {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a || view < 0 || view >= VirtualCameraRig::kGridViews) return std::nullopt;
  // p_virtual = R (p - c) + c: the virtual camera sits at R^T (0 - c) + c with up R^T (-e_y).
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  const DepthFrame& frame = document_->frame();
  // The original camera's vertical field of view, so that the scene looks as the depth image does.
  return Pose{CameraRigLayer::cameraCentre(rig, view, c), c, rig.rotation(view).transpose() * kUp,
              2 * std::atan(frame.height() / (2 * frame.intrinsics.fy)) * 180 / kPi};
}

std::optional<SceneView::Pose> SceneView::viewpointPose(Viewpoint viewpoint) const {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a) return std::nullopt;
  switch (viewpoint) {
    case Viewpoint::OriginalCamera:
      return virtualCameraPose(VirtualCameraRig::kOriginalView);
    case Viewpoint::Overview:
      return framing(kOverviewDirection, kUp, rigAndHandPoints());
    // From the right, level with the hand: the cap's profile is an arc, the rays a fan.
    case Viewpoint::Side:
      return framing(Eigen::Vector3d(1, 0, 0), kUp, rigAndHandPoints());
    // From above, the cameras' side at the bottom of the picture.
    case Viewpoint::Top:
      return framing(kUp, Eigen::Vector3d(0, 0, 1), rigAndHandPoints());
  }
  return std::nullopt;
}

void SceneView::showViewpoint(Viewpoint viewpoint) {
  const std::optional<Pose> pose = viewpointPose(viewpoint);
  if (!pose) {
    if (viewpoint == Viewpoint::Overview) placeInitialCamera();  // the cloud from the original camera
    update();
    return;
  }
  moveTo(*pose, animationMs_, viewpoint == Viewpoint::OriginalCamera ? VirtualCameraRig::kOriginalView : -1);
  if (viewpoint == Viewpoint::Overview) autoPose_ = *pose;  // `r`: the scene frames itself again on resizes
  const QString names[] = {tr("Rig overview"), tr("Looking through the original camera"), tr("Side view"),
                           tr("Top view")};
  emit message(names[static_cast<int>(viewpoint)]);
}

void SceneView::resetCamera() {
  if (!document_->isOpen() || !document_->currentAnalysis()) {
    VtkViewWidget::resetCamera();
    return;
  }
  showViewpoint(Viewpoint::Overview);
}

void SceneView::lookThroughOriginalCamera() { lookThroughVirtualCamera(VirtualCameraRig::kOriginalView); }

void SceneView::lookThroughVirtualCamera(int view) {
  const std::optional<Pose> pose = virtualCameraPose(view);
  if (!pose) return;
  moveTo(*pose, animationMs_, view);
  emit message(view == VirtualCameraRig::kOriginalView ? tr("Looking through the original camera")
                                                       : tr("Looking through virtual camera %1").arg(view));
}

// --- teaching mode ---------------------------------------------------------------------------------------

void SceneView::showTeachingStage(int stage) {
  stopCameraMotion();
  stagePending_ = false;
  const std::array<SkeletonLayer*, 5> layers = skeletonLayers();
  const int previous = stage_;
  stage_ = stage < 0 ? -1 : std::min(stage, int(PipelineStrip::StageCount) - 1);
  // The stages show and hide skeletons; the user's own choice comes back with the end of teaching mode.
  // So does the camera: where the user had it, or the overview framed afresh if the scene had placed it.
  if (previous < 0 && stage_ >= 0) {
    for (size_t k = 0; k < layers.size(); ++k) userSkeletons_[k] = layers[k]->isWanted();
    userPose_ = cameraIsAutomatic() ? std::nullopt : std::optional<Pose>(currentPose());
    userThroughView_ = throughView_;
  } else if (previous >= 0 && stage_ < 0) {
    for (size_t k = 0; k < layers.size(); ++k) layers[k]->setVisible(userSkeletons_[k]);
  }
  showAnalysis();
  updateCloudEmphasis();
  // Each stage shows only what it explains: the skeletons of the later stages wait for them.
  if (stage_ >= 0) {
    const bool poses = stage_ == PipelineStrip::Poses, fused = stage_ == PipelineStrip::Fused;
    for (auto [layer, on] : {std::pair{picked_.get(), poses},
                             {fused_.get(), fused},
                             {truth_.get(), fused},
                             {corrected_.get(), false},
                             {secondRun_.get(), false}})
      layer->setVisible(on);
  }
  const bool analysed = document_->currentAnalysis() != nullptr;
  // Before the frame's analysis there is no rig to move to: the stage's camera waits for it.
  stagePending_ = stage_ >= 0 && !analysed;
  if (stage_ < 0 || !analysed) {
    showLegend();
    // After the legend, which the overview's framing leaves room for.
    if (previous >= 0 && stage_ < 0) {
      if (userPose_)
        moveTo(*userPose_, animationMs_, userThroughView_);
      else if (analysed)
        showViewpoint(Viewpoint::Overview);
    }
    update();
    return;
  }
  cameraPlaced_ = true;  // the stage's camera, not the overview, when the analysis comes
  const FrameAnalysis* a = document_->currentAnalysis();
  const Eigen::Vector3d& c = a->crop.centreXyzMm;
  const Eigen::Vector3d closeUp =
      Eigen::Vector3d(0.8, -0.5, -1.0).normalized();  // three-quarter, near the original camera
  const std::optional<Estimate> estimate = document_->currentEstimate();
  const int shown = document_->pickedView() >= 0           ? document_->pickedView()
                    : estimate && !estimate->views.empty() ? estimate->views.front()
                                                           : VirtualCameraRig::kOriginalView;
  const int slow = std::max(animationMs_, 3 * animationMs_);
  switch (stage_) {
    case PipelineStrip::Depth:
      lookThroughOriginalCamera();
      break;
    case PipelineStrip::Crop:
      moveTo(framing(-c, kUp, cubeCorners()), animationMs_);
      break;
    case PipelineStrip::PointCloud:
      // The cloud turning: the eye circles the hand until the next stage or the user's hand takes over.
      moveTo(framing(closeUp, kUp, cubeCorners()), animationMs_);
      connect(animation_, &QVariantAnimation::finished, orbit_, qOverload<>(&QTimer::start));
      if (animationMs_ <= 0 || !isVisible()) orbit_->start();
      break;
    case PipelineStrip::Cameras:
    case PipelineStrip::Confidences:
    case PipelineStrip::TopN:
      showViewpoint(Viewpoint::Overview);
      break;
    case PipelineStrip::Views:
      // From the original camera to the virtual one whose rendering the gallery shows.
      if (const std::optional<Pose> original = virtualCameraPose(VirtualCameraRig::kOriginalView)) applyPose(*original);
      if (const std::optional<Pose> target = virtualCameraPose(shown)) moveTo(*target, slow, shown);
      emit message(tr("Flying to virtual camera %1").arg(shown));
      break;
    case PipelineStrip::Poses:
    case PipelineStrip::Fused:
      moveTo(framing(closeUp, kUp, cubeCorners()), animationMs_);
      break;
    default:
      break;
  }
  showLegend();
  update();
}

// --- picking and hovering ----------------------------------------------------------------------------------

int SceneView::cameraAt(const QPoint& point) const {
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a || !rig_->actor()->GetVisibility()) return -1;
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
  stopCameraMotion();  // the user's hand takes over from an animation or the orbit
  if (throughView_ >= 0) {
    throughView_ = -1;
    showAnalysis();
  }
  press_ = event->position().toPoint();
  VtkViewWidget::mousePressEvent(event);
}

void SceneView::wheelEvent(QWheelEvent* event) {
  stopCameraMotion();
  VtkViewWidget::wheelEvent(event);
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
