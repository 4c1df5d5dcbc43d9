// The metrics dock's two plots.
#include "hv/widgets/MetricsWidget.h"

#include "hv/core/JointLayout.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <numeric>

namespace hv::widgets {

MetricsWidget::MetricsWidget(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("metrics");
  connect(document_, &StudioDocument::sweepChanged, this, &MetricsWidget::refresh);
  connect(document_, &StudioDocument::selectionChanged, this, &MetricsWidget::refresh);
  connect(document_, &StudioDocument::modelChanged, this, &MetricsWidget::refresh);
  connect(document_, &StudioDocument::comparisonsChanged, this, qOverload<>(&QWidget::update));
}

void MetricsWidget::refresh() {
  const SelectionOptions options = document_->selectionOptions();
  ours_ = document_->sweep()->evaluation(options);
  colours_.clear();
  for (Finger f : JointLayout::byName(document_->bundle().info().jointLayout).jointFingers) {
    const auto c = fingerColour(f);
    colours_.emplace_back(c[0], c[1], c[2]);
  }
  title_ = ours_ ? tr("%1-%2 over %3 frames: mean %4 mm")
                       .arg(QString::fromStdString(selectorName(options.selector)).toUpper())
                       .arg(options.views)
                       .arg(ours_->frames)
                       .arg(ours_->meanErrorMm, 0, 'f', 1)
                 : QString();
  update();
}

QColor MetricsWidget::comparisonColour(int index) {
  static const QColor colours[] = {QColor(255, 150, 60), QColor(150, 230, 110), QColor(230, 110, 230),
                                   QColor(240, 220, 90), QColor(150, 150, 255)};
  return colours[index % 5];
}

namespace {
QPainterPath successCurve(const MethodEvaluation& evaluation, const QRect& box) {
  QPainterPath path;
  for (int t = 0; t <= 80; ++t) {
    const double share = evaluation.successRate(t);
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
  const std::vector<MethodEvaluation>& comparisons = document_->comparisons();
  static const std::vector<double> none;
  const std::vector<double>& joints = ours_ ? ours_->perJointErrorMm : none;
  if (joints.empty() && comparisons.empty()) {
    p.drawText(
        rect(), Qt::AlignCenter | Qt::TextWordWrap,
        tr("Analyse the recording (Timeline \u203a Analyse all) to see per-joint errors and the success curve."));
    return;
  }
  p.setRenderHint(QPainter::Antialiasing);
  p.drawText(QRect(6, 2, width() - 12, 18), Qt::AlignLeft,
             joints.empty() ? tr("Not analysed yet (Analyse All)") : title_);
  // Per-joint bars.
  const QRect bars(34, 24, width() - 44, height() / 2 - 40);
  const double top = joints.empty() ? 1.0 : std::max(1.0, *std::max_element(joints.begin(), joints.end())) * 1.1;
  const double w = bars.width() / static_cast<double>(joints.size());
  p.setPen(QColor(120, 120, 120));
  p.drawLine(bars.bottomLeft(), bars.bottomRight());
  p.drawText(QRect(0, bars.top() - 4, 32, 14), Qt::AlignRight, QString::number(top, 'f', 0));
  p.drawText(QRect(0, bars.bottom() - 10, 32, 14), Qt::AlignRight, "0");
  for (size_t j = 0; j < joints.size(); ++j) {
    const double h = bars.height() * joints[j] / top;
    p.fillRect(QRectF(bars.left() + j * w + 1, bars.bottom() - h, std::max(1.0, w - 2), h),
               j < colours_.size() ? colours_[j] : QColor(180, 180, 180));
  }
  p.setPen(QColor(200, 200, 200));
  p.drawText(QRect(bars.left(), bars.bottom() + 2, bars.width(), 14), Qt::AlignCenter, tr("mean error per joint (mm)"));
  // Success curve: 0..80 mm.
  const QRect curve(34, height() / 2 + 4, width() - 44, height() / 2 - 30);
  p.setPen(QColor(120, 120, 120));
  p.drawRect(curve);
  for (size_t m = 0; m < comparisons.size(); ++m) {
    p.setPen(QPen(comparisonColour(static_cast<int>(m)), 1.5));
    p.drawPath(successCurve(comparisons[m], curve));
    p.drawText(
        QRect(curve.left() + 6, curve.top() + 4 + 14 * static_cast<int>(m + 1), curve.width() - 12, 14), Qt::AlignRight,
        tr("%1: %2 mm").arg(QString::fromStdString(comparisons[m].name)).arg(comparisons[m].meanErrorMm, 0, 'f', 2));
  }
  if (ours_) {
    p.setPen(QPen(QColor(90, 200, 255), 2));
    p.drawPath(successCurve(*ours_, curve));
    if (!comparisons.empty())
      p.drawText(QRect(curve.left() + 6, curve.top() + 4, curve.width() - 12, 14), Qt::AlignRight,
                 tr("HandView (current options)"));
  }
  p.setPen(QColor(200, 200, 200));
  p.drawText(QRect(0, curve.top() - 4, 32, 14), Qt::AlignRight, "100%");
  p.drawText(QRect(curve.left(), curve.bottom() + 2, curve.width(), 14), Qt::AlignCenter,
             tr("frames with every joint within t (t = 0…80 mm)"));
}

}  // namespace hv::widgets
