// The 5x5 gallery of rendered virtual views in rig order: each colour-mapped, with that view's 2D joints
// (and the ground truth's), its confidence as a bar and a number, a badge when selected, its error.
// With corrected joints (annotation) it draws them too and lets the user drag them, or pick points for
// placing a joint from two views.
#pragma once

#include "hv/core/FrameAnalysis.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/ViewSelection.h"

#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

namespace hv::widgets {

class StudioDocument;

class ViewGallery : public QWidget {
  Q_OBJECT

 public:
  // Shows the document's current frame: its analysis under the selection options, its ground truth and
  // its corrected joints; a click on a view picks it in the document.
  explicit ViewGallery(StudioDocument* document, QWidget* parent = nullptr);
  // Picking mode: a click reports the view and crop pixel (pointPicked) instead of picking the view.
  void setPicking(bool on) { picking_ = on; }
  // The geometry of the views shown (from the last analysis), for mapping crop pixels to 3D.
  const std::optional<ViewGeometry>& geometry() const { return geometry_; }
  // Widget position of crop pixel `uvCrop` of `view`, and back (nothing outside every view).
  QPointF widgetPosition(int view, const Eigen::Vector2d& uvCrop) const;
  std::optional<std::pair<int, Eigen::Vector2d>> cropPosition(const QPointF& widgetPoint) const;
  // Where corrected joint `joint` is drawn in `view` (crop pixels); nothing without corrected joints.
  std::optional<Eigen::Vector2d> annotationJointInView(int view, int joint) const;
  QSize sizeHint() const override { return {420, 420}; }
  QSize minimumSizeHint() const override { return {250, 250}; }

 signals:
  // A corrected joint dragged to crop pixel `uvCrop` of `view`; `finished` on release.
  void jointDragged(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished);
  void pointPicked(int view, const Eigen::Vector2d& uvCrop);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void refresh();
  void refreshAnnotation();
  // `confidence`: the active net's softmax over all 25 views; `truthXyzMm`: ground truth, if any.
  void setAnalysis(const FrameAnalysis& analysis, const JointLayout& layout, const Estimate& estimate,
                   const std::vector<double>& confidence, const std::optional<Eigen::MatrixX3d>& truthXyzMm);
  void clear();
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
  StudioDocument* document_;
  std::optional<ViewGeometry> geometry_;
  std::optional<Eigen::MatrixX3d> annotation_;
  bool picking_ = false;
  int dragView_ = -1, dragJoint_ = -1;
};

}  // namespace hv::widgets
