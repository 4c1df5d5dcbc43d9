// Metrics of the analysed recording under the current options: mean error per joint (bars, coloured by
// finger) and the success-frame curve (share of frames whose worst joint is within t mm), drawn with QPainter from
// hv::Evaluation's numbers.
#pragma once

#include "hv/core/Evaluation.h"

#include <QWidget>
#include <optional>
#include <vector>

namespace hv::widgets {

class StudioDocument;

class MetricsWidget : public QWidget {
  Q_OBJECT

 public:
  // The document's sweep evaluated under its selection options, beside the results imported for comparison.
  explicit MetricsWidget(StudioDocument* document, QWidget* parent = nullptr);
  static QColor comparisonColour(int index);
  QSize sizeHint() const override { return {360, 380}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void refresh();
  StudioDocument* document_;
  std::optional<MethodEvaluation> ours_;
  std::vector<QColor> colours_;
  QString title_;
};

}  // namespace hv::widgets
