// The gallery of the 25 rendered views.
#include "hv/widgets/ViewGallery.h"

#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/JointNames.h"
#include "hv/widgets/SkeletonStyle.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewInspector.h"

#include "hv/core/HandCrop.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/VirtualCameraRig.h"

#include <QFontInfo>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace hv::widgets {
namespace {
// The rig's 5 x 5 grid: view k sits where its camera sits on the sphere (rows of elevation, columns of
// azimuth), so the gallery reads as the rig. It gives the grid up only where its pictures would be too
// small to read and another arrangement fits them far larger (a dock squeezed flat or narrow).
constexpr int kRigColumns = 5;
constexpr int kReadableSide = 48;
constexpr int kEdge = 3;  // cell edge to content: room for the picked view's frame
constexpr int kGold = 2;  // the selection frame around a view's image
constexpr int kBar = 3;   // the confidence bar's height
const QColor kBackground(24, 25, 28), kNoDepth(38, 40, 44);

// The height a cell's labels and gaps take besides the image, for lines of `line` pixels.
int zonesHeight(int line) { return 2 * line + 2 * kGold + kBar + 8; }

QFont labelFont(const QFont& base, int px, bool bold = false) {
  QFont f = base;
  f.setPixelSize(px);
  f.setBold(bold);
  return f;
}

QString errorText(double mm) { return QString::number(mm, 'f', mm < 100 ? 1 : 0) + " mm"; }

// The widest header and footer a cell must hold, at `px`: "24" and "100.0%" above, "99.9 mm" and "#25" below.
int labelWidth(const QFont& base, int px) {
  const QFontMetrics bold(labelFont(base, px, true)), plain(labelFont(base, px));
  const int header = bold.horizontalAdvance("24") + 6 + plain.horizontalAdvance(QStringLiteral("100.0%"));
  const int footer = plain.horizontalAdvance(errorText(99.9)) + 4 + bold.horizontalAdvance("#25") + 6;
  return std::max(header, footer);
}

// Depth in grey (near light, far dark): the coloured skeletons drawn over it stay the only colours.
QRgb depthGrey(float t) {
  const int g = static_cast<int>(std::lround(185 - 105 * std::clamp(t, 0.0f, 1.0f)));
  return qRgb(g, g + 2, g + 6);
}
}  // namespace

// The scene's skeleton colours: a view's estimate is the picked view's skeleton there.
QColor ViewGallery::truthColour() { return skeletonStyle(SkeletonRole::Truth).colour(); }
QColor ViewGallery::estimateColour() { return skeletonStyle(SkeletonRole::Picked).colour(); }
QColor ViewGallery::correctedColour() { return skeletonStyle(SkeletonRole::Corrected).colour(); }
QColor ViewGallery::secondRunColour() { return skeletonStyle(SkeletonRole::SecondRun).colour(); }
QColor ViewGallery::selectedColour() { return {255, 200, 40}; }

ViewGallery::ViewGallery(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("viewGallery");
  setMouseTracking(false);
  // A kept frame's analysisReady follows its frameChanged at once: the views are drawn once, for it. Should
  // it not come (the frame is analysed again, or its views cannot be drawn), the kept numbers are shown.
  connect(document_, &StudioDocument::frameChanged, this, [this](int index) {
    if (!document_->analysis(index)) {
      refresh();
      return;
    }
    refreshPending_ = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
          if (refreshPending_) refresh();
        },
        Qt::QueuedConnection);
  });
  connect(document_, &StudioDocument::analysisReady, this, [this](int index) {
    if (index == document_->frameIndex()) refresh();
  });
  connect(document_, &StudioDocument::selectionChanged, this, &ViewGallery::refresh);
  connect(document_, &StudioDocument::modelChanged, this, &ViewGallery::refresh);
  connect(document_, &StudioDocument::secondRunChanged, this, &ViewGallery::refresh);
  connect(document_->annotations(), &AnnotationDocument::frameChanged, this, [this](int frame) {
    if (frame < 0 || frame == document_->frameIndex()) refreshAnnotation();
  });
  layoutCells();
}

ViewGallery::~ViewGallery() = default;

ViewInspector* ViewGallery::inspector() const { return inspector_; }

void ViewGallery::refresh() {
  refreshPending_ = false;
  const FrameAnalysis* a = document_->currentAnalysis();
  const std::optional<Estimate> estimate = document_->currentEstimate();
  if (!a || !estimate) {
    clear();
    return;
  }
  setAnalysis(*a, JointLayout::byName(document_->bundle().info().jointLayout), *estimate,
              StudioDocument::confidences(*a, document_->selectionOptions()), document_->groundTruth());
  // The second run's answer for this frame, seen from each view as ours is.
  const std::optional<Estimate> second = document_->secondRunEstimate();
  for (int v = 0; second && geometry_ && v < static_cast<int>(views_.size()); ++v) {
    for (Eigen::Index j = 0; j < second->xyzMm.rows(); ++j) {
      const Eigen::Vector3d p = geometry_->originalXyzToCrop(v, second->xyzMm.row(j).transpose());
      views_[static_cast<size_t>(v)].secondRun.emplace_back(p.x(), p.y());
    }
  }
  refreshAnnotation();
}

void ViewGallery::refreshAnnotation() {
  const AnnotationDocument* annotations = document_->annotations();
  annotation_.reset();
  if (document_->isOpen() && annotations->isOpen())
    annotation_ = annotations->frame(document_->frameIndex()).jointsXyzMm;
  changed();
}

void ViewGallery::clear() {
  views_.clear();
  geometry_.reset();
  annotation_.reset();
  dragView_ = dragJoint_ = -1;
  changed();
}

void ViewGallery::changed() {
  update();
  emit shown();
}

QString ViewGallery::jointName(int joint) const {
  return joint >= 0 && joint < jointCount() ? QString::fromStdString(jointNames_[static_cast<size_t>(joint)])
                                            : QString();
}

void ViewGallery::layoutCells() {
  const int count = views_.empty() ? 25 : static_cast<int>(views_.size());
  const int w = std::max(1, width()), h = std::max(1, height());
  // Fitting the labels measures text for every column count: done again only when what it depends on changed.
  const QString key = QString("%1 %2 %3 %4").arg(count).arg(w).arg(h).arg(font().key());
  if (key == layoutKey_) return;
  layoutKey_ = key;
  struct Fit {
    int columns, cellWidth, cellHeight, side, px;
  };
  // The labels' sizes were drawn for 12-pixel type: they grow with the widget's (presenter mode's larger
  // type), as the scene's do.
  const double type = std::max(9, QFontInfo(font()).pixelSize()) / 12.0;
  auto fit = [&](int columns) {
    const int rows = (count + columns - 1) / columns;
    Fit f{columns, w / columns, h / rows, 0, 6};
    const int content = f.cellWidth - 2 * kEdge;
    // The largest label size whose header and footer fit across the cell.
    f.px = std::clamp(static_cast<int>(f.cellWidth * type / 8), 6, static_cast<int>(std::lround(14 * type)));
    while (f.px > 6 && labelWidth(font(), f.px) > content) --f.px;
    if (labelWidth(font(), f.px) > content) return f;  // labels would collide: no layout
    const int line = QFontMetrics(labelFont(font(), f.px, true)).height();
    f.side = std::min(content - 2 * kGold, f.cellHeight - 2 * kEdge - zonesHeight(line));
    return f;
  };
  Fit best = fit(std::min(kRigColumns, count));
  for (int c = 1; c <= count && best.side < kReadableSide; ++c) {
    const Fit f = fit(c);
    if (f.side > best.side * 3 / 2) best = f;
  }
  columns_ = best.columns;
  cellWidth_ = std::max(1, best.cellWidth);
  cellHeight_ = std::max(1, best.cellHeight);
  imageSide_ = std::max(1, best.side);
  fontPx_ = best.px;
  left_ = (w - columns_ * cellWidth_) / 2;
  top_ = (h - ((count + columns_ - 1) / columns_) * cellHeight_) / 2;
}

ViewGallery::Cell ViewGallery::cellLayout(int view) const {
  Cell c;
  c.fontPx = fontPx_;
  c.cell =
      QRect(left_ + (view % columns_) * cellWidth_, top_ + (view / columns_) * cellHeight_, cellWidth_, cellHeight_);
  const QRect content = c.cell.adjusted(kEdge, kEdge, -kEdge, -kEdge);
  const QFontMetrics bold(labelFont(font(), fontPx_, true)), plain(labelFont(font(), fontPx_));
  const int line = bold.height();
  const int labels = std::min(content.width(), std::max(imageSide_ + 2 * kGold, labelWidth(font(), fontPx_)));
  const int block = imageSide_ + zonesHeight(line);
  const int top = content.top() + std::max(0, (content.height() - block) / 2);
  const int x = content.left() + (content.width() - labels) / 2;
  c.header = QRect(x, top, labels, line + 1);
  c.image =
      QRect(content.left() + (content.width() - imageSide_) / 2, c.header.bottom() + 2 + kGold, imageSide_, imageSide_);
  c.selectionFrame = c.image.adjusted(-kGold, -kGold, kGold, kGold);
  c.footer = QRect(x, c.selectionFrame.bottom() + 2, labels, line + 1 + kBar + 1);
  c.indexLabel = QRect(c.header.left(), c.header.top(), c.header.width(), line);
  const View* v = view >= 0 && view < static_cast<int>(views_.size()) ? &views_[static_cast<size_t>(view)] : nullptr;
  if (v && v->rank >= 0) {
    const int badge = bold.horizontalAdvance("#" + QString::number(v->rank + 1)) + 6;
    c.rankBadge = QRect(c.footer.right() - badge + 1, c.footer.top(), badge, line);
  }
  if (v && v->errorMm >= 0) {
    const int text = plain.horizontalAdvance(errorText(v->errorMm)) + 2;
    c.errorLabel = QRect(c.footer.left(), c.footer.top(), text, line);
  }
  c.confidenceBar = QRect(c.footer.left(), c.footer.top() + line + 1, c.footer.width(), kBar);
  return c;
}

QPointF ViewGallery::widgetPosition(int view, const Eigen::Vector2d& uvCrop) const {
  const QRect r = cellLayout(view).image;
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  return {r.left() + uvCrop.x() * s, r.top() + uvCrop.y() * s};
}

std::optional<std::pair<int, Eigen::Vector2d>> ViewGallery::cropPosition(const QPointF& point) const {
  for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
    const QRect r = cellLayout(i).image;
    if (!QRectF(r).contains(point)) continue;
    const double s = r.width() / static_cast<double>(HandCrop::kSize);
    return std::pair{i, Eigen::Vector2d((point.x() - r.left()) / s, (point.y() - r.top()) / s)};
  }
  return std::nullopt;
}

int ViewGallery::viewAt(const QPointF& point) const {
  for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
    if (QRectF(cellLayout(i).cell).contains(point)) return i;
  }
  return -1;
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
  // A kept analysis may come without its rendered views (they follow with analysisReady): its views show
  // no depth until then, and their joints and numbers already.
  const bool rendered = a.renderedViewsMm.size() >= static_cast<size_t>(count) * size * size;
  // Each whole millimetre of the cube's depth has its grey, the same as depthGrey gives it: a table of
  // them colours the 25 views without a division per pixel.
  const QRgb noDepth = kNoDepth.rgb(), nearest = depthGrey(0), farthest = depthGrey(1);
  const int lowMm = static_cast<int>(std::floor(nearMm)), highMm = static_cast<int>(std::ceil(farMm));
  std::vector<QRgb> greys(rendered && highMm >= lowMm ? static_cast<size_t>(highMm - lowMm + 1) : 0);
  for (int d = lowMm; d <= highMm && !greys.empty(); ++d)
    greys[static_cast<size_t>(d - lowMm)] = depthGrey((static_cast<float>(d) - nearMm) / (farMm - nearMm));
  for (int v = 0; v < count; ++v) {
    View& out = views_[static_cast<size_t>(v)];
    out.image = QImage(size, size, QImage::Format_RGB32);
    const std::int32_t* depth = rendered ? a.renderedViewsMm.data() + static_cast<size_t>(v) * size * size : nullptr;
    if (!depth) out.image.fill(kNoDepth);
    for (int y = 0; depth && y < size; ++y) {
      auto* row = reinterpret_cast<QRgb*>(out.image.scanLine(y));
      for (int x = 0; x < size; ++x) {
        const std::int32_t d = depth[y * size + x];
        row[x] = d <= 0 ? noDepth : d < lowMm ? nearest : d > highMm ? farthest : greys[static_cast<size_t>(d - lowMm)];
      }
    }
    const Eigen::MatrixX3d& uvd = a.views[static_cast<size_t>(v)].uvdCrop;
    for (Eigen::Index j = 0; j < uvd.rows(); ++j) out.joints.emplace_back(uvd(j, 0), uvd(j, 1));
    if (truth) {
      for (Eigen::Index j = 0; j < truth->rows(); ++j) {
        const Eigen::Vector3d p = geometry.originalXyzToCrop(v, truth->row(j).transpose());
        out.truth.emplace_back(p.x(), p.y());
      }
      const Eigen::MatrixX3d& xyz = a.views[static_cast<size_t>(v)].xyzMm;
      if (xyz.rows() == truth->rows() && xyz.rows() > 0) out.errorMm = (xyz - *truth).rowwise().norm().mean();
    }
    out.confidence = v < static_cast<int>(confidence.size()) ? confidence[static_cast<size_t>(v)] : 0;
  }
  for (size_t k = 0; k < estimate.views.size(); ++k) {
    if (estimate.views[k] < 0 || estimate.views[k] >= count) continue;
    View& v = views_[static_cast<size_t>(estimate.views[k])];
    v.rank = static_cast<int>(k);
    v.weight = k < estimate.weights.size() ? estimate.weights[k] : -1;
  }
  bones_ = layout.bones;
  jointNames_ = JointNames::display(layout.jointNames);
  layoutCells();  // shown by refresh(), with the second run's joints and the corrected ones
}

QString ViewGallery::toolTipText(int view) const {
  if (view < 0 || view >= static_cast<int>(views_.size())) return {};
  const View& v = views_[static_cast<size_t>(view)];
  int selected = 0;
  for (const View& w : views_) selected += w.rank >= 0;
  QStringList lines{tr("View %1").arg(view), tr("Confidence: %1%").arg(100 * v.confidence, 0, 'f', 1)};
  if (v.rank >= 0)
    lines << tr("Selected: rank %1 of %2, fusion weight %3").arg(v.rank + 1).arg(selected).arg(v.weight, 0, 'f', 3);
  else
    lines << tr("Not selected");
  lines << (v.errorMm >= 0 ? tr("Error: %1 mm (mean over the joints)").arg(v.errorMm, 0, 'f', 1)
                           : tr("Error: no ground truth"));
  lines << tr("Double-click to open it large");
  return lines.join('\n');
}

void ViewGallery::paintView(QPainter& p, int view, const QRectF& r, double lineScale) const {
  if (view < 0 || view >= static_cast<int>(views_.size())) return;
  const View& v = views_[static_cast<size_t>(view)];
  p.save();
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(r, v.image);
  p.setRenderHint(QPainter::Antialiasing);
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  auto at = [&](const QPointF& c) { return QPointF(r.left() + c.x() * s, r.top() + c.y() * s); };
  // Each skeleton over a dark halo, so that it reads on light and dark depth alike.
  auto skeleton = [&](const std::vector<QPointF>& joints, const QColor& colour, double width, double dot,
                      bool square = false) {
    if (joints.empty()) return;
    for (int pass = 0; pass < 2; ++pass) {
      p.setPen(
          QPen(pass == 0 ? QColor(0, 0, 0, 170) : colour, pass == 0 ? width + 2 : width, Qt::SolidLine, Qt::FlatCap));
      for (const auto& [a, b] : bones_) {
        if (a < static_cast<int>(joints.size()) && b < static_cast<int>(joints.size()))
          p.drawLine(at(joints[static_cast<size_t>(a)]), at(joints[static_cast<size_t>(b)]));
      }
    }
    p.setPen(QPen(QColor(0, 0, 0, 170), 1));
    p.setBrush(colour);
    for (const QPointF& q : joints) {
      if (square)
        p.drawRect(QRectF(at(q) - QPointF(dot, dot), QSizeF(2 * dot, 2 * dot)));
      else
        p.drawEllipse(at(q), dot, dot);
    }
    p.setBrush(Qt::NoBrush);
  };
  skeleton(v.truth, truthColour(), 1.0 * lineScale, 1.2 * lineScale);
  // The second run's joints are squares, as in the scene: apart from the estimate's balls by shape too.
  skeleton(v.secondRun, secondRunColour(), 1.2 * lineScale, 1.8 * lineScale,
           skeletonStyle(SkeletonRole::SecondRun).squareJoints);
  skeleton(v.joints, estimateColour(), 1.4 * lineScale, 1.4 * lineScale);
  if (annotation_ && geometry_) {  // corrected joints: white-rimmed magenta, drawn over the estimate
    std::vector<QPointF> points;
    for (int j = 0; j < static_cast<int>(annotation_->rows()); ++j) {
      const Eigen::Vector2d c = *annotationJointInView(view, j);
      points.emplace_back(c.x(), c.y());
    }
    p.setPen(QPen(correctedColour(), 1.2 * lineScale));
    for (const auto& [a, b] : bones_) {
      if (a < static_cast<int>(points.size()) && b < static_cast<int>(points.size()))
        p.drawLine(at(points[static_cast<size_t>(a)]), at(points[static_cast<size_t>(b)]));
    }
    p.setPen(QPen(Qt::white, 1));
    p.setBrush(correctedColour());
    const double radius = std::max(2.5, 2.0 * lineScale);
    for (const QPointF& q : points) p.drawEllipse(at(q), radius, radius);
  }
  p.restore();
}

void ViewGallery::resizeEvent(QResizeEvent* event) {
  layoutCells();
  QWidget::resizeEvent(event);
}

void ViewGallery::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() != QEvent::FontChange) return;
  layoutCells();
  update();
}

void ViewGallery::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), kBackground);
  if (views_.empty()) {
    p.setPen(QColor(160, 160, 160));
    p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
               tr("The 25 virtual views appear here once the frame is analysed."));
    return;
  }
  double best = 1e-12;
  for (const View& v : views_) best = std::max(best, v.confidence);
  const QFont bold = labelFont(font(), fontPx_, true), plain = labelFont(font(), fontPx_);
  const double lineScale = std::clamp(imageSide_ / 110.0, 1.0, 2.0);
  for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
    const View& v = views_[static_cast<size_t>(i)];
    const Cell c = cellLayout(i);
    paintView(p, i, c.image, lineScale);
    p.setRenderHint(QPainter::Antialiasing, false);
    if (v.rank >= 0) {  // selected: a gold frame around the image
      p.setPen(QPen(selectedColour(), 2));
      p.setBrush(Qt::NoBrush);
      p.drawRect(QRectF(c.selectionFrame).adjusted(1, 1, -1, -1));
    }
    p.setFont(bold);
    p.setPen(Qt::white);
    p.drawText(c.indexLabel, Qt::AlignLeft | Qt::AlignVCenter, QString::number(i));
    p.setFont(plain);
    p.setPen(QColor(200, 205, 215));
    p.drawText(c.indexLabel, Qt::AlignRight | Qt::AlignVCenter,
               QString::number(100 * v.confidence, 'f', 1) + QStringLiteral("%"));
    if (!c.errorLabel.isEmpty()) {
      p.setPen(QColor(225, 225, 225));
      p.drawText(c.errorLabel, Qt::AlignLeft | Qt::AlignVCenter, errorText(v.errorMm));
    }
    if (!c.rankBadge.isEmpty()) {
      p.setRenderHint(QPainter::Antialiasing);
      p.setPen(Qt::NoPen);
      p.setBrush(selectedColour());
      p.drawRoundedRect(c.rankBadge, 3, 3);
      p.setBrush(Qt::NoBrush);
      p.setFont(bold);
      p.setPen(QColor(30, 25, 10));
      p.drawText(c.rankBadge, Qt::AlignCenter, "#" + QString::number(v.rank + 1));
      p.setRenderHint(QPainter::Antialiasing, false);
    }
    // Confidence: a bar as long as the view's share of the most confident view's.
    p.fillRect(c.confidenceBar, QColor(50, 52, 58));
    p.fillRect(
        QRect(c.confidenceBar.left(), c.confidenceBar.top(),
              static_cast<int>(std::lround(c.confidenceBar.width() * v.confidence / best)), c.confidenceBar.height()),
        QColor(90, 200, 255));
    if (i == document_->pickedView()) {  // on the cell's edge, clear of every label
      p.setPen(QPen(Qt::white, 2, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
      p.drawRect(QRectF(c.cell).adjusted(1, 1, -1, -1));
    }
  }
}

bool ViewGallery::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int view = viewAt(help->pos());
    if (view < 0) {
      QToolTip::hideText();
      event->ignore();
    } else {
      QToolTip::showText(help->globalPos(), toolTipText(view), this, cellLayout(view).cell);
    }
    return true;
  }
  return QWidget::event(event);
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
    double best = 7.0;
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
  const QRect r = cellLayout(dragView_).image;
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  emit jointDragged(dragView_, dragJoint_,
                    {(event->position().x() - r.left()) / s, (event->position().y() - r.top()) / s}, false);
}

void ViewGallery::mouseReleaseEvent(QMouseEvent* event) {
  if (dragJoint_ < 0) return;
  const QRect r = cellLayout(dragView_).image;
  const double s = r.width() / static_cast<double>(HandCrop::kSize);
  const int view = dragView_, joint = dragJoint_;
  dragView_ = dragJoint_ = -1;
  emit jointDragged(view, joint, {(event->position().x() - r.left()) / s, (event->position().y() - r.top()) / s}, true);
}

void ViewGallery::mouseDoubleClickEvent(QMouseEvent* event) {
  const int view = viewAt(event->position());
  if (view < 0 || picking_) return;
  // The double-click's first press picked the view: it stays picked, shown large.
  if (document_->pickedView() != view) document_->setPickedView(view);
  openInspector(view);
}

void ViewGallery::openInspector(int view) {
  if (!inspector_) {
    inspector_ = new ViewInspector(this, document_);
    connect(inspector_, &ViewInspector::jointDragged, this, &ViewGallery::jointDragged);
    connect(inspector_, &ViewInspector::pointPicked, this, &ViewGallery::pointPicked);
  }
  inspector_->setView(view);
  inspector_->show();
  inspector_->raise();
  inspector_->activateWindow();
}

}  // namespace hv::widgets
