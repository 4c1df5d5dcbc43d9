// The large single-view inspector.
#include "hv/widgets/ViewInspector.h"

#include "hv/core/HandCrop.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace hv::widgets {
namespace {
constexpr int kMargin = 10;
}

ViewInspector::ViewInspector(ViewGallery* gallery, StudioDocument* document)
    : QDialog(gallery), gallery_(gallery), document_(document) {
  setObjectName("viewInspector");
  setMouseTracking(true);
  setMinimumSize(320, 380);
  resize(sizeHint());
  connect(gallery_, &ViewGallery::shown, this, &ViewInspector::refresh);
}

void ViewInspector::setView(int view) {
  view_ = std::clamp(view, 0, 24);
  hovered_.reset();
  hoverText_.clear();
  refresh();
}

void ViewInspector::refresh() {
  setWindowTitle(tr("Virtual View %1 \u2014 frame %2").arg(view_).arg(document_->frameIndex() + 1));
  update();
}

int ViewInspector::headerHeight() const { return 2 * fontMetrics().height() + kMargin; }
int ViewInspector::legendHeight() const { return 2 * fontMetrics().height() + kMargin; }

QRect ViewInspector::canvas() const {
  const QRect space = rect().adjusted(kMargin, headerHeight(), -kMargin, -legendHeight());
  const int side = std::max(1, std::min(space.width(), space.height()));
  return {space.left() + (space.width() - side) / 2, space.top() + (space.height() - side) / 2, side, side};
}

QPointF ViewInspector::widgetPosition(const Eigen::Vector2d& uvCrop) const {
  const QRect c = canvas();
  const double s = c.width() / static_cast<double>(HandCrop::kSize);
  return {c.left() + uvCrop.x() * s, c.top() + uvCrop.y() * s};
}

std::optional<Eigen::Vector2d> ViewInspector::cropPosition(const QPointF& point) const {
  const QRect c = canvas();
  if (!QRectF(c).contains(point)) return std::nullopt;
  const double s = c.width() / static_cast<double>(HandCrop::kSize);
  return Eigen::Vector2d((point.x() - c.left()) / s, (point.y() - c.top()) / s);
}

std::optional<std::pair<int, int>> ViewInspector::jointAt(const QPointF& point) const {
  if (view_ >= static_cast<int>(gallery_->views().size())) return std::nullopt;
  const ViewGallery::View& v = gallery_->views()[static_cast<size_t>(view_)];
  std::optional<std::pair<int, int>> best;
  double nearest = 9.0;
  auto consider = [&](const QPointF& uv, int joint, int skeleton) {
    const QPointF q = widgetPosition({uv.x(), uv.y()});
    const double d = std::hypot(q.x() - point.x(), q.y() - point.y());
    if (d < nearest || (skeleton == 2 && d <= nearest)) nearest = d, best = std::pair{joint, skeleton};
  };
  for (size_t j = 0; j < v.truth.size(); ++j) consider(v.truth[j], static_cast<int>(j), 0);
  for (size_t j = 0; j < v.joints.size(); ++j) consider(v.joints[j], static_cast<int>(j), 1);
  for (int j = 0; gallery_->hasAnnotation() && j < gallery_->jointCount(); ++j) {  // corrected last: they win ties
    if (const auto uv = gallery_->annotationJointInView(view_, j)) consider(QPointF(uv->x(), uv->y()), j, 2);
  }
  return best;
}

void ViewInspector::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 25, 28));
  const QRect c = canvas();
  const int line = fontMetrics().height();
  p.setPen(QColor(225, 225, 225));
  if (view_ >= static_cast<int>(gallery_->views().size())) {
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("This frame is not analysed yet."));
    return;
  }
  // The numbers, in words the gallery's tooltip uses.
  QStringList facts = gallery_->toolTipText(view_).split('\n');
  facts.removeLast();  // "double-click to open it large": it is open
  const QRect header(kMargin, kMargin / 2, width() - 2 * kMargin, headerHeight() - kMargin / 2);
  p.drawText(header, Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, facts.join(QStringLiteral(" \u00b7 ")));
  gallery_->paintView(p, view_, c, std::clamp(c.width() / 180.0, 1.5, 3.5));
  // The legend: one swatch per skeleton drawn.
  p.setRenderHint(QPainter::Antialiasing);
  struct Entry {
    QColor colour;
    QString name;
  };
  std::vector<Entry> entries{{ViewGallery::estimateColour(), tr("this view's estimate")}};
  if (!gallery_->views()[static_cast<size_t>(view_)].truth.empty())
    entries.push_back({ViewGallery::truthColour(), tr("ground truth")});
  if (!gallery_->views()[static_cast<size_t>(view_)].secondRun.empty())
    entries.push_back({ViewGallery::secondRunColour(), tr("second run (fused)")});
  if (gallery_->hasAnnotation()) entries.push_back({ViewGallery::correctedColour(), tr("corrected (drag to move)")});
  int x = kMargin;
  const int y = c.bottom() + kMargin / 2 + 1;
  for (const Entry& e : entries) {
    p.setPen(QPen(e.colour, 3));
    p.drawLine(QPointF(x, y + line / 2.0), QPointF(x + 18, y + line / 2.0));
    p.setPen(QColor(220, 220, 220));
    const int w = fontMetrics().horizontalAdvance(e.name);
    p.drawText(QRect(x + 24, y, w + 2, line), Qt::AlignLeft | Qt::AlignVCenter, e.name);
    x += 24 + w + 18;
  }
  p.setPen(QColor(160, 160, 160));
  p.drawText(QRect(kMargin, y + line, width() - 2 * kMargin, line), Qt::AlignLeft | Qt::AlignVCenter,
             tr("Hover a joint for its name \u00b7 \u2190 \u2192 other views"));
  if (hovered_) {  // the hovered joint ringed and named beside it
    const auto [joint, skeleton] = *hovered_;
    const ViewGallery::View& v = gallery_->views()[static_cast<size_t>(view_)];
    QPointF uv;
    if (skeleton == 0) uv = v.truth[static_cast<size_t>(joint)];
    if (skeleton == 1) uv = v.joints[static_cast<size_t>(joint)];
    if (skeleton == 2) {
      const Eigen::Vector2d a = *gallery_->annotationJointInView(view_, joint);
      uv = QPointF(a.x(), a.y());
    }
    const QPointF at = widgetPosition({uv.x(), uv.y()});
    p.setPen(QPen(Qt::white, 2));
    p.drawEllipse(at, 7, 7);
    const QRect box = fontMetrics().boundingRect(hoverText_).adjusted(-4, -2, 4, 2);
    QRect placed = box.translated((at + QPointF(10, -10)).toPoint() - box.bottomLeft());
    if (placed.right() > c.right()) placed.moveRight(static_cast<int>(at.x()) - 10);
    if (placed.top() < c.top()) placed.moveTop(static_cast<int>(at.y()) + 10);
    p.fillRect(placed, QColor(0, 0, 0, 200));
    p.setPen(Qt::white);
    p.drawText(placed, Qt::AlignCenter, hoverText_);
  }
}

void ViewInspector::mousePressEvent(QMouseEvent* event) {
  const std::optional<Eigen::Vector2d> uv = cropPosition(event->position());
  if (!uv) return;
  if (gallery_->picking()) {
    emit pointPicked(view_, *uv);
    return;
  }
  const auto joint = jointAt(event->position());
  if (joint && joint->second == 2) dragJoint_ = joint->first;
}

void ViewInspector::mouseMoveEvent(QMouseEvent* event) {
  if (dragJoint_ >= 0) {
    const QRect c = canvas();
    const double s = c.width() / static_cast<double>(HandCrop::kSize);
    emit jointDragged(view_, dragJoint_,
                      {(event->position().x() - c.left()) / s, (event->position().y() - c.top()) / s}, false);
    return;
  }
  const auto joint = jointAt(event->position());
  if (joint == hovered_) return;
  hovered_ = joint;
  hoverText_.clear();
  if (joint) {
    static const char* const kinds[] = {QT_TR_NOOP("ground truth"), QT_TR_NOOP("this view's estimate"),
                                        QT_TR_NOOP("corrected")};
    hoverText_ = tr("%1 (%2)").arg(gallery_->jointName(joint->first), tr(kinds[joint->second]));
  }
  update();
}

void ViewInspector::mouseReleaseEvent(QMouseEvent* event) {
  if (dragJoint_ < 0) return;
  const QRect c = canvas();
  const double s = c.width() / static_cast<double>(HandCrop::kSize);
  const int joint = dragJoint_;
  dragJoint_ = -1;
  emit jointDragged(view_, joint, {(event->position().x() - c.left()) / s, (event->position().y() - c.top()) / s},
                    true);
}

void ViewInspector::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Left || event->key() == Qt::Key_Right) {
    const int view = (view_ + (event->key() == Qt::Key_Left ? 24 : 1)) % 25;
    document_->setPickedView(view);
    setView(view);
    return;
  }
  QDialog::keyPressEvent(event);
}

void ViewInspector::leaveEvent(QEvent* event) {
  hovered_.reset();
  hoverText_.clear();
  update();
  QDialog::leaveEvent(event);
}

}  // namespace hv::widgets
