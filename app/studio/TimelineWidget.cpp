#include "TimelineWidget.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace hv::studio {

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
  setObjectName("timeline");
  setMinimumHeight(28);
  setToolTip(tr("Fused error per frame (green: small, red: large, grey: unknown). Click to jump."));
}

void TimelineWidget::setFrameCount(int count) {
  count_ = count;
  errors_.assign(static_cast<size_t>(count), std::nan(""));
  marks_.assign(static_cast<size_t>(count), false);
  update();
}

void TimelineWidget::setErrors(const std::vector<double>& errors) {
  errors_ = errors;
  lastWorst_ = -1;
  errors_.resize(static_cast<size_t>(count_), std::nan(""));
  update();
}

void TimelineWidget::setCurrent(int frame) {
  current_ = frame;
  update();
}

int TimelineWidget::nextWorst(int from) {
  std::vector<int> order;
  for (int i = 0; i < count_; ++i) {
    if (std::isfinite(errors_[static_cast<size_t>(i)])) order.push_back(i);
  }
  if (order.empty()) return -1;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return errors_[static_cast<size_t>(a)] > errors_[static_cast<size_t>(b)]; });
  const auto it = std::find(order.begin(), order.end(), from);
  lastWorst_ = from == lastWorst_ && it != order.end() && it + 1 != order.end() ? *(it + 1) : order.front();
  return lastWorst_;
}

void TimelineWidget::setMarks(const std::vector<bool>& marks) {
  marks_ = marks;
  marks_.resize(static_cast<size_t>(count_), false);
  update();
}

int TimelineWidget::nextMarked(int from) const {
  for (int k = 1; k <= count_; ++k) {
    const int i = ((from + k) % count_ + count_) % count_;
    if (i < static_cast<int>(marks_.size()) && marks_[static_cast<size_t>(i)]) return i;
  }
  return -1;
}

int TimelineWidget::frameAt(int x) const {
  if (count_ <= 0) return -1;
  return std::clamp(static_cast<int>(x / std::max(1.0, width() / static_cast<double>(count_))), 0, count_ - 1);
}

void TimelineWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 31, 34));
  if (count_ <= 0) return;
  double worst = 0;
  for (double e : errors_) {
    if (std::isfinite(e)) worst = std::max(worst, e);
  }
  const double w = width() / static_cast<double>(count_);
  for (int i = 0; i < count_; ++i) {
    const double e = errors_[static_cast<size_t>(i)];
    QColor c(70, 70, 74);
    if (std::isfinite(e) && worst > 0) {
      const double t = std::clamp(e / worst, 0.0, 1.0);
      c = QColor::fromHsvF(static_cast<float>((1 - t) * 0.33), 0.85f, 0.9f);  // green -> red
    }
    p.fillRect(QRectF(i * w, 4, std::max(1.0, w), height() - 8), c);
  }
  for (int i = 0; i < static_cast<int>(marks_.size()); ++i) {
    if (marks_[static_cast<size_t>(i)]) p.fillRect(QRectF(i * w, 0, std::max(2.0, w), 5), QColor(255, 80, 220));
  }
  p.setPen(QPen(Qt::white, 2));
  const double x = (current_ + 0.5) * w;
  p.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void TimelineWidget::mousePressEvent(QMouseEvent* event) {
  const int f = frameAt(static_cast<int>(event->position().x()));
  if (f >= 0) emit frameRequested(f);
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() & Qt::LeftButton) mousePressEvent(event);
}

}  // namespace hv::studio
