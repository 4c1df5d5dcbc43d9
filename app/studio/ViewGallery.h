// The 5x5 gallery of rendered virtual views in rig order: each colour-mapped, with that view's 2D joints
// (and the ground truth's), its confidence as a bar and a number, a badge when selected, its error.
#pragma once

#include "hv/FrameAnalysis.h"
#include "hv/JointLayout.h"
#include "hv/ViewSelection.h"

#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

namespace hv::studio {

class ViewGallery : public QWidget {
  Q_OBJECT

 public:
  explicit ViewGallery(QWidget* parent = nullptr);
  // `confidence`: the active net's softmax over all 25 views; `truthXyzMm`: ground truth, if any.
  void setAnalysis(const FrameAnalysis& analysis, const JointLayout& layout, const Estimate& estimate,
                   const std::vector<double>& confidence, const std::optional<Eigen::MatrixX3d>& truthXyzMm);
  void clear();
  void setPickedView(int view);
  int pickedView() const { return picked_; }
  QSize sizeHint() const override { return {420, 420}; }
  QSize minimumSizeHint() const override { return {250, 250}; }

 signals:
  void viewClicked(int view);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QRect cell(int view) const;
  struct View {
    QImage image;
    std::vector<QPointF> joints, truth;  // crop pixels
    double confidence = 0;
    double errorMm = -1;
    int rank = -1;  // position among the selected views, -1 when not selected
  };
  std::vector<View> views_;
  std::vector<std::pair<int, int>> bones_;
  std::vector<QColor> jointColours_;
  int picked_ = -1;
};

}  // namespace hv::studio
