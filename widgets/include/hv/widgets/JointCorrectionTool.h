// Correcting the current frame's joints with the mouse: starting from the fused estimate, the ground truth
// or the previous frame's correction, dragging a joint in a rendered view (at its depth there, or snapped
// to the surface that view saw), and placing a joint where the rays of two clicks in two views meet.
// Every edit is one undoable change of the document's annotations.
#pragma once

#include "hv/core/RayTriangulation.h"
#include "hv/io/AnnotationSet.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <optional>

namespace hv::widgets {

class AnnotationPanel;
class StudioDocument;
class ViewGallery;

class JointCorrectionTool : public QObject {
  Q_OBJECT

 public:
  // Listens to the panel's correction buttons and the gallery's drags and clicks.
  JointCorrectionTool(StudioDocument* document, ViewGallery* gallery, AnnotationPanel* panel,
                      QObject* parent = nullptr);

  // "fused", "truth" or "previous"; false (with problem() from the document) when there is nothing to start from.
  bool start(const QString& source);

 private:
  // The current frame's annotation with its joints started from `source`; nothing (and problem()) when
  // there is nothing to start from.
  std::optional<FrameAnnotation> started(const QString& source);
  void drag(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished);
  void pick(int view, const Eigen::Vector2d& uvCrop);

  StudioDocument* document_;
  ViewGallery* gallery_;
  AnnotationPanel* panel_;
  std::optional<Ray> firstPick_;  // placing a joint: the ray of the first click
  int firstPickView_ = -1;
  int dragSerial_ = 0;  // one undo step per drag
};

}  // namespace hv::widgets
