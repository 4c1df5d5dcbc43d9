// The gallery of the 25 rendered views.
#include "hv/widgets/ViewGallery.h"

#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"

#include "hv/core/DepthColourMap.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/VirtualCameraRig.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace hv::widgets {
namespace {
constexpr int kColumns = 5;
}

ViewGallery::ViewGallery(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("viewGallery");
  setMouseTracking(false);
  connect(document_, &StudioDocument::frameChanged, this, &ViewGallery::refresh);
  connect(document_, &StudioDocument::analysisReady, this, [this](int index) {
    if (index == document_->frameIndex()) refresh();
  });
  connect(document_, &StudioDocument::selectionChanged, this, &ViewGallery::refresh);
  connect(document_, &StudioDocument::modelChanged, this, &ViewGallery::refresh);
  connect(document_->annotations(), &AnnotationDocument::frameChanged, this, [this](int frame) {
    if (frame < 0 || frame == document_->frameIndex()) refreshAnnotation();
  });
}

void ViewGallery::refresh() {
  const FrameAnalysis* a = document_->currentAnalysis();
  const std::optional<Estimate> estimate = document_->currentEstimate();
  if (!a || !estimate) {
    clear();
    return;
  }
  setAnalysis(*a, JointLayout::byName(document_->bundle().info().jointLayout), *estimate,
              StudioDocument::confidences(*a, document_->selectionOptions()), document_->groundTruth());
  refreshAnnotation();
}

void ViewGallery::refreshAnnotation() {
  const AnnotationDocument* annotations = document_->annotations();
  annotation_.reset();
  if (document_->isOpen() && annotations->isOpen())
    annotation_ = annotations->frame(document_->frameIndex()).jointsXyzMm;
  update();
}

void ViewGallery::clear() {
  views_.clear();
  geometry_.reset();
  annotation_.reset();
  dragView_ = dragJoint_ = -1;
  update();
}

QPointF ViewGallery::widgetPosition(int view, const Eigen::Vector2d& uvCrop) const {
  const QRect r = cell(view).adjusted(2, 2, -2, -2);
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  return {r.left() + uvCrop.x() * s, r.top() + uvCrop.y() * s};
}

std::optional<std::pair<int, Eigen::Vector2d>> ViewGallery::cropPosition(const QPointF& point) const {
  for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
    const QRect r = cell(i).adjusted(2, 2, -2, -2);
    if (!QRectF(r).contains(point)) continue;
    const double s = r.width() / static_cast<double>(HandCrop::kSize);
    return std::pair{i, Eigen::Vector2d((point.x() - r.left()) / s, (point.y() - r.top()) / s)};
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> ViewGallery::annotationJointInView(int view, int joint) const {
  if (!annotation_ || !geometry_ || joint < 0 || joint >= annotation_->rows()) return std::nullopt;
  return geometry_->originalXyzToCrop(view, annotation_->row(joint).transpose()).head<2>();
}

void ViewGallery::setAnalysis(const FrameAnalysis& a, const JointLayout& layout, const Estimate& estimate,
                              const std::vector<double>& confidence, const std::optional<Eigen::MatrixX3d>& truth) {
  const int size = HandCrop::kSize, count = static_cast<int>(a.views.size());
  const ViewGeometry geometry(a.crop, a.intrinsics, VirtualCameraRig::grid25());
  geometry_ = geometry;
  const float nearMm = static_cast<float>(a.crop.centreUvd.z() - a.crop.cubeMm.z() / 2);
  const float farMm = static_cast<float>(a.crop.centreUvd.z() + a.crop.cubeMm.z() / 2);
  views_.assign(static_cast<size_t>(count), View());
  for (int v = 0; v < count; ++v) {
    View& out = views_[static_cast<size_t>(v)];
    out.image = QImage(size, size, QImage::Format_RGB32);
    const std::int32_t* depth = a.renderedViewsMm.data() + static_cast<size_t>(v) * size * size;
    for (int y = 0; y < size; ++y) {
      auto* row = reinterpret_cast<QRgb*>(out.image.scanLine(y));
      for (int x = 0; x < size; ++x) {
        const std::int32_t d = depth[y * size + x];
        if (d <= 0) {
          row[x] = qRgb(38, 40, 44);
          continue;
        }
        const auto c = depthColour((static_cast<float>(d) - nearMm) / (farMm - nearMm));
        row[x] = qRgb(c[0], c[1], c[2]);
      }
    }
    const Eigen::MatrixX3d& uvd = a.views[static_cast<size_t>(v)].uvdCrop;
    for (Eigen::Index j = 0; j < uvd.rows(); ++j) out.joints.emplace_back(uvd(j, 0), uvd(j, 1));
    if (truth) {
      for (Eigen::Index j = 0; j < truth->rows(); ++j) {
        const Eigen::Vector3d p = geometry.originalXyzToCrop(v, truth->row(j).transpose());
        out.truth.emplace_back(p.x(), p.y());
      }
      out.errorMm = (a.views[static_cast<size_t>(v)].xyzMm - *truth).rowwise().norm().mean();
    }
    out.confidence = v < static_cast<int>(confidence.size()) ? confidence[static_cast<size_t>(v)] : 0;
  }
  for (size_t k = 0; k < estimate.views.size(); ++k) {
    if (estimate.views[k] >= 0 && estimate.views[k] < count)
      views_[static_cast<size_t>(estimate.views[k])].rank = static_cast<int>(k);
  }
  bones_ = layout.bones;
  jointColours_.clear();
  for (Finger f : layout.jointFingers) {
    const auto c = fingerColour(f);
    jointColours_.emplace_back(c[0], c[1], c[2]);
  }
  update();
}

QRect ViewGallery::cell(int view) const {
  const int side = std::max(1, std::min(width(), height()) / kColumns);
  return {(view % kColumns) * side, (view / kColumns) * side, side, side};
}

void ViewGallery::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 25, 28));
  if (views_.empty()) {
    p.setPen(QColor(160, 160, 160));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("The 25 virtual views appear here once the frame is analysed."));
    return;
  }
  p.setRenderHint(QPainter::Antialiasing);
  double best = 1e-12;
  for (const View& v : views_) best = std::max(best, v.confidence);
  for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
    const View& v = views_[static_cast<size_t>(i)];
    const QRect r = cell(i).adjusted(2, 2, -2, -2);
    p.drawImage(r, v.image);
    const double s = r.width() / static_cast<double>(HandCrop::kSize);
    auto at = [&](const QPointF& c) { return QPointF(r.left() + c.x() * s, r.top() + c.y() * s); };
    if (!v.truth.empty()) {
      p.setPen(QPen(QColor(255, 255, 255, 150), 1));
      for (const auto& [a, b] : bones_)
        p.drawLine(at(v.truth[static_cast<size_t>(a)]), at(v.truth[static_cast<size_t>(b)]));
    }
    for (const auto& [a, b] : bones_) {
      p.setPen(QPen(jointColours_[static_cast<size_t>(b)], std::max(1.0, 1.6 * s)));
      p.drawLine(at(v.joints[static_cast<size_t>(a)]), at(v.joints[static_cast<size_t>(b)]));
    }
    if (annotation_ && geometry_) {  // corrected joints: white-rimmed magenta, drawn over the estimate
      std::vector<QPointF> points;
      for (int j = 0; j < static_cast<int>(annotation_->rows()); ++j) {
        const Eigen::Vector2d c = *annotationJointInView(i, j);
        points.push_back(at(QPointF(c.x(), c.y())));
      }
      p.setPen(QPen(QColor(255, 80, 220), std::max(1.0, 1.2 * s)));
      for (const auto& [a, b] : bones_) {
        if (a < static_cast<int>(points.size()) && b < static_cast<int>(points.size()))
          p.drawLine(points[static_cast<size_t>(a)], points[static_cast<size_t>(b)]);
      }
      p.setPen(QPen(Qt::white, 1));
      p.setBrush(QColor(255, 80, 220));
      const double radius = std::max(2.5, 1.5 * s);
      for (const QPointF& q : points) p.drawEllipse(q, radius, radius);
      p.setBrush(Qt::NoBrush);
    }
    // Confidence: a bar along the bottom edge and the number (per cent of the softmax over 25).
    const int bar = std::max(3, r.height() / 28);
    p.fillRect(QRect(r.left(), r.bottom() - bar, r.width(), bar), QColor(0, 0, 0, 160));
    p.fillRect(QRect(r.left(), r.bottom() - bar, static_cast<int>(r.width() * v.confidence / best), bar),
               QColor(90, 200, 255));
    p.setPen(Qt::white);
    QFont f = p.font();
    f.setPixelSize(std::max(8, r.height() / 11));
    p.setFont(f);
    QString label = QString::number(i) + "  " + QString::number(100 * v.confidence, 'f', 1) + "%";
    if (v.errorMm >= 0) label += "  " + QString::number(v.errorMm, 'f', 1) + " mm";
    p.drawText(r.adjusted(3, 1, -2, -bar), Qt::AlignLeft | Qt::AlignTop, label);
    if (v.rank >= 0) {  // selected: a gold frame and its rank
      p.setPen(QPen(QColor(255, 200, 40), 3));
      p.drawRect(r.adjusted(1, 1, -1, -1));
      p.drawText(r.adjusted(2, 1, -4, -bar), Qt::AlignRight | Qt::AlignTop, "#" + QString::number(v.rank + 1));
    }
    if (i == document_->pickedView()) {
      p.setPen(QPen(Qt::white, 2, Qt::DashLine));
      p.drawRect(r.adjusted(4, 4, -4, -4));
    }
  }
}

void ViewGallery::mousePressEvent(QMouseEvent* event) {
  const auto at = cropPosition(event->position());
  if (!at) return;
  const auto [view, uv] = *at;
  if (picking_) {
    emit pointPicked(view, uv);
    return;
  }
  if (annotation_) {  // a corrected joint under the pointer (within a few screen pixels) starts a drag
    const double grab = 7.0;
    double best = grab;
    for (int j = 0; j < annotation_->rows(); ++j) {
      const QPointF q = widgetPosition(view, *annotationJointInView(view, j));
      const double d = std::hypot(q.x() - event->position().x(), q.y() - event->position().y());
      if (d < best) best = d, dragJoint_ = j;
    }
    if (dragJoint_ >= 0) {
      dragView_ = view;
      return;
    }
  }
  document_->setPickedView(document_->pickedView() == view ? -1 : view);
}

void ViewGallery::mouseMoveEvent(QMouseEvent* event) {
  if (dragJoint_ < 0) return;
  const QRect r = cell(dragView_).adjusted(2, 2, -2, -2);
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  emit jointDragged(dragView_, dragJoint_,
                    {(event->position().x() - r.left()) / s, (event->position().y() - r.top()) / s}, false);
}

void ViewGallery::mouseReleaseEvent(QMouseEvent* event) {
  if (dragJoint_ < 0) return;
  const QRect r = cell(dragView_).adjusted(2, 2, -2, -2);
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  const int view = dragView_, joint = dragJoint_;
  dragView_ = dragJoint_ = -1;
  emit jointDragged(view, joint, {(event->position().x() - r.left()) / s, (event->position().y() - r.top()) / s}, true);
}

}  // namespace hv::widgets
