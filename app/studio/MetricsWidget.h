// Metrics of the analysed recording under the current options: mean error per joint (bars, coloured by
// finger) and the success-frame curve (share of frames whose worst joint is within t mm), drawn with QPainter.
#pragma once

#include "hv/core/JointLayout.h"

#include <QWidget>
#include <vector>

namespace hv::studio {

class MetricsWidget : public QWidget {
  Q_OBJECT

 public:
  explicit MetricsWidget(QWidget* parent = nullptr);
  // Empty vectors: nothing analysed yet.
  void setMetrics(const JointLayout& layout, const std::vector<double>& jointErrorsMm,
                  const std::vector<double>& frameMaxErrorsMm, const QString& title);
  // Other methods' results (imported UVD files) drawn beside ours on the success curve: a name and each
  // frame's largest joint error (mm).
  struct Comparison {
    QString name;
    std::vector<double> frameMaxErrorsMm;
    double meanErrorMm = 0;
  };
  void setComparisons(const std::vector<Comparison>& comparisons);
  const std::vector<Comparison>& comparisons() const { return comparisons_; }
  static QColor comparisonColour(int index);
  QSize sizeHint() const override { return {360, 380}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<double> joints_, frameMax_;
  std::vector<QColor> colours_;
  std::vector<std::string> names_;
  QString title_;
  std::vector<Comparison> comparisons_;
};

}  // namespace hv::studio
