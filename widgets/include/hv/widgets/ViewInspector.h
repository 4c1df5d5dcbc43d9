// One virtual view shown large, beside the gallery it was opened from (a double-click there): the view's
// depth, its estimate and the ground truth legible with a legend, each joint's name on hover, and joint
// correction as in the gallery (dragging a corrected joint, or picking points for placing one).
#pragma once

#include <Eigen/Core>
#include <QDialog>
#include <optional>

namespace hv::widgets {

class StudioDocument;
class ViewGallery;

class ViewInspector : public QDialog {
  Q_OBJECT

 public:
  // Shows what `gallery` shows for one view, and follows it (new frames, options, corrections).
  ViewInspector(ViewGallery* gallery, StudioDocument* document);
  void setView(int view);
  int view() const { return view_; }
  // The square the view is drawn in, and the mapping of its crop pixels to widget pixels and back.
  QRect canvas() const;
  QPointF widgetPosition(const Eigen::Vector2d& uvCrop) const;
  std::optional<Eigen::Vector2d> cropPosition(const QPointF& point) const;
  // What the pointer is over: "joint name (skeleton)", empty over no joint.
  QString hoverText() const { return hoverText_; }
  QSize sizeHint() const override { return {620, 720}; }

 signals:
  void jointDragged(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished);
  void pointPicked(int view, const Eigen::Vector2d& uvCrop);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void refresh();
  int headerHeight() const;
  int legendHeight() const;
  // The joint nearest `point` within a few pixels: its index and which skeleton (0 truth, 1 estimate, 2 corrected).
  std::optional<std::pair<int, int>> jointAt(const QPointF& point) const;

  ViewGallery* gallery_;
  StudioDocument* document_;
  int view_ = 0;
  int dragJoint_ = -1;
  std::optional<std::pair<int, int>> hovered_;
  QString hoverText_;
};

}  // namespace hv::widgets
