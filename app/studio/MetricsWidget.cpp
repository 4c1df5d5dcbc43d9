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

void MetricsWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(28, 29, 32));
  p.setPen(QColor(220, 220, 220));
  if (joints_.empty()) {
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("Analyse the recording (Timeline \u203a Analyse all) to see per-joint errors and the success curve."));
    return;
  }
  p.setRenderHint(QPainter::Antialiasing);
  p.drawText(QRect(6, 2, width() - 12, 18), Qt::AlignLeft, title_);
  // Per-joint bars.
  const QRect bars(34, 24, width() - 44, height() / 2 - 40);
  const double top = std::max(1.0, *std::max_element(joints_.begin(), joints_.end())) * 1.1;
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
  std::vector<double> sorted = frameMax_;
  std::sort(sorted.begin(), sorted.end());
  QPainterPath path;
  for (int t = 0; t <= 80; ++t) {
    const double share = sorted.empty() ? 0 : (std::upper_bound(sorted.begin(), sorted.end(), double(t)) - sorted.begin()) /
                                                  static_cast<double>(sorted.size());
    const QPointF at(curve.left() + curve.width() * t / 80.0, curve.bottom() - curve.height() * share);
    t == 0 ? path.moveTo(at) : path.lineTo(at);
  }
  p.setPen(QPen(QColor(90, 200, 255), 2));
  p.drawPath(path);
  p.setPen(QColor(200, 200, 200));
  p.drawText(QRect(0, curve.top() - 4, 32, 14), Qt::AlignRight, "100%");
  p.drawText(QRect(curve.left(), curve.bottom() + 2, curve.width(), 14), Qt::AlignCenter,
             tr("frames with every joint within t (t = 0\u202680 mm)"));
}

}  // namespace hv::studio
