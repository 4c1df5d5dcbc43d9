// The frame timeline with its error strip.
#include "hv/widgets/TimelineWidget.h"

#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace hv::widgets {

TimelineWidget::TimelineWidget(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("timeline");
  setMinimumHeight(28);
  setToolTip(tr("Fused error per frame (green: small, red: large, grey: unknown). Click to jump."));
  connect(document_, &StudioDocument::recordingOpened, this, [this] {
    setFrameCount(document_->frameCount());
    refreshErrors();
    refreshMarks();
  });
  connect(document_, &StudioDocument::frameChanged, this, [this](int frame) {
    current_ = frame;
    update();
  });
  connect(document_, &StudioDocument::sweepChanged, this, &TimelineWidget::refreshErrors);
  connect(document_, &StudioDocument::selectionChanged, this, &TimelineWidget::refreshErrors);
  connect(document_, &StudioDocument::secondRunChanged, this, &TimelineWidget::refreshDifferences);
  connect(document_->annotations(), &AnnotationDocument::frameChanged, this, &TimelineWidget::refreshMarks);
  connect(document_->annotations(), &AnnotationDocument::tagListChanged, this, &TimelineWidget::refreshMarks);
  if (document_->isOpen()) {  // made after the recording opened
    setFrameCount(document_->frameCount());
    current_ = document_->frameIndex();
    refreshErrors();
    refreshMarks();
  }
}

void TimelineWidget::setMarkFilter(const QString& filter) {
  filter_ = filter;
  refreshMarks();
}

void TimelineWidget::refreshMarks() {
  marks_.assign(static_cast<size_t>(count_), false);
  for (const auto& [index, a] : document_->annotations()->set().frames()) {
    if (index < count_) marks_[static_cast<size_t>(index)] = a.matches(filter_.toStdString());
  }
  stripChanged();
}

void TimelineWidget::refreshErrors() {
  std::vector<double> errors = document_->sweep()->frameErrors(document_->selectionOptions());
  errors.resize(static_cast<size_t>(count_), std::nan(""));
  // Other errors start Next Worst's walk afresh; the same ones (a picked view, compare mode) keep it.
  const bool same = std::equal(errors.begin(), errors.end(), errors_.begin(), errors_.end(),
                               [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); });
  if (!same) {
    lastWorst_ = -1;
    errors_ = std::move(errors);
    errorOrder_.clear();
  }
  refreshDifferences();
}

void TimelineWidget::refreshDifferences() {
  if (!document_->hasSecondRun()) {
    differences_.clear();
  } else {
    differences_ = document_->runDifferences(document_->selectionOptions());
    differences_.resize(static_cast<size_t>(count_), std::nan(""));
  }
  lastDisagreement_ = -1;
  differenceOrder_.clear();
  stripChanged();
  setToolTip(differences_.empty()
                 ? tr("Fused error per frame (green: small, red: large, grey: unknown). Click to jump.")
                 : tr("How far the two runs' fused poses are apart per frame (light: close, deep violet: far, grey: "
                      "unknown). Click to jump."));
}

void TimelineWidget::setFrameCount(int count) {
  count_ = count;
  errors_.assign(static_cast<size_t>(count), std::nan(""));
  errorOrder_.clear();
  marks_.assign(static_cast<size_t>(count), false);
  stripChanged();
}

int TimelineWidget::nextWorst(int from) { return nextLargest(errors_, errorOrder_, from, lastWorst_); }

int TimelineWidget::nextBiggestDisagreement(int from) {
  return nextLargest(differences_, differenceOrder_, from, lastDisagreement_);
}

int TimelineWidget::nextLargest(const std::vector<double>& values, std::vector<int>& order, int from, int& last) {
  if (order.empty()) {
    for (int i = 0; i < static_cast<int>(values.size()); ++i) {
      if (std::isfinite(values[static_cast<size_t>(i)])) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return values[static_cast<size_t>(a)] > values[static_cast<size_t>(b)]; });
  }
  if (order.empty()) return -1;
  // Where `from` stands in the walk: its value's place, then the frame itself among equal values.
  auto it = order.end();
  if (from == last && from >= 0 && from < static_cast<int>(values.size()) &&
      std::isfinite(values[static_cast<size_t>(from)])) {
    const double v = values[static_cast<size_t>(from)];
    it = std::lower_bound(order.begin(), order.end(), v,
                          [&](int a, double value) { return values[static_cast<size_t>(a)] > value; });
    while (it != order.end() && *it != from && values[static_cast<size_t>(*it)] == v) ++it;
    if (it != order.end() && *it != from) it = order.end();
  }
  last = it != order.end() && it + 1 != order.end() ? *(it + 1) : order.front();
  return last;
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
  // The inverse of paintEvent's column placement (frame i from i * width / count), also when the frames
  // outnumber the pixels.
  return std::clamp(static_cast<int>(x * static_cast<double>(count_) / std::max(1, width())), 0, count_ - 1);
}

void TimelineWidget::stripChanged() {
  strip_ = QImage();
  update();
}

void TimelineWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  strip_ = QImage();
}

void TimelineWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if (strip_.size() != size() * devicePixelRatioF()) {
    strip_ = QImage(size() * devicePixelRatioF(), QImage::Format_RGB32);
    strip_.setDevicePixelRatio(devicePixelRatioF());
    strip_.fill(QColor(30, 31, 34));
    QPainter s(&strip_);
    const bool differences = !differences_.empty();
    const std::vector<double>& values = differences ? differences_ : errors_;
    double worst = 0;
    for (double e : values) {
      if (std::isfinite(e)) worst = std::max(worst, e);
    }
    auto colour = [&](double e) {
      if (!std::isfinite(e) || worst <= 0) return QColor(70, 70, 74);
      const double t = std::clamp(e / worst, 0.0, 1.0);
      return differences
                 ? QColor::fromHsvF(0.78f, static_cast<float>(0.15 + 0.85 * t), static_cast<float>(1.0 - 0.35 * t))
                 : QColor::fromHsvF(static_cast<float>((1 - t) * 0.33), 0.85f, 0.9f);  // green -> red
    };
    const double w = width() / static_cast<double>(std::max(1, count_));
    if (w >= 1) {
      for (int i = 0; i < count_ && i < static_cast<int>(values.size()); ++i)
        s.fillRect(QRectF(i * w, 4, w, height() - 8), colour(values[static_cast<size_t>(i)]));
      for (int i = 0; i < static_cast<int>(marks_.size()); ++i) {
        if (marks_[static_cast<size_t>(i)]) s.fillRect(QRectF(i * w, 0, std::max(2.0, w), 5), QColor(255, 80, 220));
      }
    } else {
      // More frames than pixels: each column shows the largest value among its frames, so that no bad
      // frame disappears between pixels, and a mark where any of them is marked.
      for (int x = 0; x < width(); ++x) {
        const int first = std::min(count_, static_cast<int>(std::floor(x / w))),
                  last = std::min(count_, std::max(first + 1, static_cast<int>(std::floor((x + 1) / w))));
        double largest = std::nan("");
        bool marked = false;
        for (int i = first; i < last && i < static_cast<int>(values.size()); ++i) {
          const double e = values[static_cast<size_t>(i)];
          if (std::isfinite(e) && !(largest >= e)) largest = e;
          marked = marked || (i < static_cast<int>(marks_.size()) && marks_[static_cast<size_t>(i)]);
        }
        s.fillRect(QRectF(x, 4, 1, height() - 8), colour(largest));
        if (marked) s.fillRect(QRectF(x, 0, 2, 5), QColor(255, 80, 220));
      }
    }
  }
  p.drawImage(QPointF(0, 0), strip_);
  if (count_ <= 0) return;
  const double w = width() / static_cast<double>(count_);
  if (const std::optional<std::pair<int, int>> r = document_->reselection()) {
    const QString text =
        tr("Selecting the views of every frame\u2026 %1%").arg(r->second > 0 ? 100 * r->first / r->second : 0);
    p.setPen(Qt::white);
    p.drawText(rect().adjusted(6, 0, -6, 0), Qt::AlignCenter, text);
  }
  p.setPen(QPen(Qt::white, 2));
  const double x = (current_ + 0.5) * w;
  p.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void TimelineWidget::mousePressEvent(QMouseEvent* event) {
  const int f = frameAt(static_cast<int>(event->position().x()));
  if (f >= 0 && f != document_->frameIndex()) document_->goToFrame(f);
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() & Qt::LeftButton) mousePressEvent(event);
}

}  // namespace hv::widgets
