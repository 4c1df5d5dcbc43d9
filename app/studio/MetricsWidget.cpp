#include "MetricsWidget.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <numeric>

namespace hv::studio {

MetricsWidget::MetricsWidget(QWidget* parent) : QWidget(parent) { setObjectName("metrics"); }

void MetricsWidget::setMetrics(const JointLayout& layout, const std::vector<double>& joints,
                               const std::vector<double>& frameMax, const QString& title) {
  joints_ = joints;
  frameMax_ = frameMax;
  title_ = title;
  colours_.clear();
  for (Finger f : layout.jointFingers) {
    const auto c = fingerColour(f);
    colours_.emplace_back(c[0], c[1], c[2]);
  }
  names_ = layout.jointNames;
  update();
}

void MetricsWidget::setComparisons(const std::vector<Comparison>& comparisons) {
  comparisons_ = comparisons;
  update();
}

QColor MetricsWidget::comparisonColour(int index) {
  static const QColor colours[] = {QColor(255, 150, 60), QColor(150, 230, 110), QColor(230, 110, 230), QColor(240, 220, 90),
                                   QColor(150, 150, 255)};
  return colours[index % 5];
}

namespace {
QPainterPath successCurve(const std::vector<double>& frameMax, const QRect& box) {
  std::vector<double> sorted = frameMax;
  std::sort(sorted.begin(), sorted.end());
  QPainterPath path;
  for (int t = 0; t <= 80; ++t) {
    const double share = sorted.empty() ? 0 : (std::upper_bound(sorted.begin(), sorted.end(), double(t)) - sorted.begin()) /
                                                  static_cast<double>(sorted.size());
    const QPointF at(box.left() + box.width() * t / 80.0, box.bottom() - box.height() * share);
    t == 0 ? path.moveTo(at) : path.lineTo(at);
  }
  return path;
}
}  // namespace

void MetricsWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(28, 29, 32));
  p.setPen(QColor(220, 220, 220));
  if (joints_.empty() && comparisons_.empty()) {
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("Analyse the recording (Timeline \u203a Analyse all) to see per-joint errors and the success curve."));
    return;
  }
  p.setRenderHint(QPainter::Antialiasing);
  p.drawText(QRect(6, 2, width() - 12, 18), Qt::AlignLeft, joints_.empty() ? tr("Not analysed yet (Analyse All)") : title_);
  // Per-joint bars.
  const QRect bars(34, 24, width() - 44, height() / 2 - 40);
  const double top = joints_.empty() ? 1.0 : std::max(1.0, *std::max_element(joints_.begin(), joints_.end())) * 1.1;
  const double w = bars.width() / static_cast<double>(joints_.size());
  p.setPen(QColor(120, 120, 120));
  p.drawLine(bars.bottomLeft(), bars.bottomRight());
  p.drawText(QRect(0, bars.top() - 4, 32, 14), Qt::AlignRight, QString::number(top, 'f', 0));
  p.drawText(QRect(0, bars.bottom() - 10, 32, 14), Qt::AlignRight, "0");
  for (size_t j = 0; j < joints_.size(); ++j) {
    const double h = bars.height() * joints_[j] / top;
    p.fillRect(QRectF(bars.left() + j * w + 1, bars.bottom() - h, std::max(1.0, w - 2), h),
               j < colours_.size() ? colours_[j] : QColor(180, 180, 180));
  }
  p.setPen(QColor(200, 200, 200));
  p.drawText(QRect(bars.left(), bars.bottom() + 2, bars.width(), 14), Qt::AlignCenter, tr("mean error per joint (mm)"));
  // Success curve: 0..80 mm.
  const QRect curve(34, height() / 2 + 4, width() - 44, height() / 2 - 30);
  p.setPen(QColor(120, 120, 120));
  p.drawRect(curve);
  for (size_t m = 0; m < comparisons_.size(); ++m) {
    p.setPen(QPen(comparisonColour(static_cast<int>(m)), 1.5));
    p.drawPath(successCurve(comparisons_[m].frameMaxErrorsMm, curve));
    p.drawText(QRect(curve.left() + 6, curve.top() + 4 + 14 * static_cast<int>(m + 1), curve.width() - 12, 14), Qt::AlignRight,
               tr("%1: %2 mm").arg(comparisons_[m].name).arg(comparisons_[m].meanErrorMm, 0, 'f', 2));
  }
  if (!frameMax_.empty()) {
    p.setPen(QPen(QColor(90, 200, 255), 2));
    p.drawPath(successCurve(frameMax_, curve));
    if (!comparisons_.empty()) p.drawText(QRect(curve.left() + 6, curve.top() + 4, curve.width() - 12, 14), Qt::AlignRight, tr("HandView (current options)"));
  }
  p.setPen(QColor(200, 200, 200));
  p.drawText(QRect(0, curve.top() - 4, 32, 14), Qt::AlignRight, "100%");
  p.drawText(QRect(curve.left(), curve.bottom() + 2, curve.width(), 14), Qt::AlignCenter,
             tr("frames with every joint within t (t = 0…80 mm)"));
}

}  // namespace hv::studio
