// The gallery of the 25 rendered virtual views in rig order, filling its dock: each view's depth in grey
// with that view's 2D joints (amber) and the ground truth's (near-white), the corrected joints (magenta)
// when there are any and a second run's fused joints when one is loaded, in the scene's skeleton colours
// (SkeletonStyle); above each view its index and confidence and, when selected, its rank; below, its
// error and a confidence bar. Hover says the numbers, a double-click opens the view large (ViewInspector),
// and with corrected joints the user drags them, or picks points for placing a joint from two views.
#pragma once

#include "hv/core/FrameAnalysis.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/ViewSelection.h"

#include <QImage>
#include <QPointer>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

class QPainter;

namespace hv::widgets {

class StudioDocument;
class ViewInspector;

class ViewGallery : public QWidget {
  Q_OBJECT

 public:
  // One view as shown: its rendering and joints in crop pixels, and its numbers.
  struct View {
    QImage image;
    std::vector<QPointF> joints, truth;  // crop pixels
    std::vector<QPointF> secondRun;      // the second run's fused joints (crop pixels), when one is loaded
    double confidence = 0;               // the active net's softmax over the 25 views
    double weight = -1;                  // fusion weight when selected, else -1
    double errorMm = -1;                 // mean joint error against the ground truth, -1 without one
    int rank = -1;                       // position among the selected views, -1 when not selected
  };
  // Where a cell's parts are, in widget pixels: the zones never overlap, and the labels stay inside the
  // cell, clear of the picked view's frame (drawn on the cell's edge) and of the selection frame.
  struct Cell {
    QRect cell, header, image, footer;
    QRect indexLabel, rankBadge, errorLabel, confidenceBar;  // empty when not shown
    QRect selectionFrame;                                    // the gold frame's outer edge (selected views)
    int fontPx = 0;
  };

  // Shows the document's current frame: its analysis under the selection options, its ground truth and
  // its corrected joints; a click on a view picks it in the document.
  explicit ViewGallery(StudioDocument* document, QWidget* parent = nullptr);
  ~ViewGallery() override;
  // Picking mode: a click reports the view and crop pixel (pointPicked) instead of picking the view.
  void setPicking(bool on) { picking_ = on; }
  bool picking() const { return picking_; }
  // The geometry of the views shown (from the last analysis), for mapping crop pixels to 3D.
  const std::optional<ViewGeometry>& geometry() const { return geometry_; }
  // Widget position of crop pixel `uvCrop` of `view`, and back (nothing outside every view).
  QPointF widgetPosition(int view, const Eigen::Vector2d& uvCrop) const;
  std::optional<std::pair<int, Eigen::Vector2d>> cropPosition(const QPointF& widgetPoint) const;
  // Where corrected joint `joint` is drawn in `view` (crop pixels); nothing without corrected joints.
  std::optional<Eigen::Vector2d> annotationJointInView(int view, int joint) const;
  bool hasAnnotation() const { return annotation_.has_value(); }
  int jointCount() const { return static_cast<int>(jointNames_.size()); }
  QString jointName(int joint) const;
  // The views shown (empty before an analysis) and where each is laid out.
  const std::vector<View>& views() const { return views_; }
  Cell cellLayout(int view) const;
  int columns() const { return columns_; }
  // What hovering `view` says: its index, confidence, weight and rank when selected, and error.
  QString toolTipText(int view) const;
  // Draws `view` (depth, ground truth, its estimate, corrected joints) into `target`, lines scaled by `lineScale`.
  void paintView(QPainter& painter, int view, const QRectF& target, double lineScale) const;
  // The large view a double-click opens (nothing before the first double-click).
  ViewInspector* inspector() const;
  // Opens (or moves) the large view onto `view`.
  void openInspector(int view);
  QSize sizeHint() const override { return {420, 520}; }
  QSize minimumSizeHint() const override { return {200, 200}; }

  // Colours of the skeletons drawn over the views.
  static QColor truthColour();
  static QColor estimateColour();
  static QColor correctedColour();
  static QColor secondRunColour();
  static QColor selectedColour();

 signals:
  // A corrected joint dragged to crop pixel `uvCrop` of `view`; `finished` on release (here or in the inspector).
  void jointDragged(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished);
  void pointPicked(int view, const Eigen::Vector2d& uvCrop);
  void shown();  // the views (or their absence) changed

 protected:
  bool event(QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  void refresh();
  void refreshAnnotation();
  // `confidence`: the active net's softmax over all 25 views; `truthXyzMm`: ground truth, if any.
  void setAnalysis(const FrameAnalysis& analysis, const JointLayout& layout, const Estimate& estimate,
                   const std::vector<double>& confidence, const std::optional<Eigen::MatrixX3d>& truthXyzMm);
  void clear();
  void layoutCells();
  int viewAt(const QPointF& point) const;
  void changed();

  std::vector<View> views_;
  std::vector<std::pair<int, int>> bones_;
  std::vector<std::string> jointNames_;
  StudioDocument* document_;
  std::optional<ViewGeometry> geometry_;
  std::optional<Eigen::MatrixX3d> annotation_;
  bool picking_ = false;
  int dragView_ = -1, dragJoint_ = -1;
  // The layout: cells of cellWidth_ x cellHeight_, images of imageSide_, in columns_ columns.
  int columns_ = 5, cellWidth_ = 1, cellHeight_ = 1, imageSide_ = 1, fontPx_ = 10, left_ = 0, top_ = 0;
  QPointer<ViewInspector> inspector_;
  QString layoutKey_;            // what the layout was fitted for: the view count, the size, the font
  bool refreshPending_ = false;  // a frame changed and its analysis is on its way
};

}  // namespace hv::widgets
