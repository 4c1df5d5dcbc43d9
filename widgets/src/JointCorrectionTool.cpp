// The joint-correction interactions of the gallery and the annotation dock.
#include "hv/widgets/JointCorrectionTool.h"

#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SurfaceSnap.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"
#include "hv/widgets/JointNames.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"

namespace hv::widgets {

JointCorrectionTool::JointCorrectionTool(StudioDocument* document, ViewGallery* gallery, AnnotationPanel* panel,
                                         QObject* parent)
    : QObject(parent), document_(document), gallery_(gallery), panel_(panel) {
  connect(panel_, &AnnotationPanel::startRequested, this, &JointCorrectionTool::start);
  connect(panel_, &AnnotationPanel::placingToggled, this, [this](bool on) {
    gallery_->setPicking(on);
    firstPick_.reset();
    firstPickView_ = -1;
    if (on) panel_->setStatus(tr("Click the selected joint in one virtual view, then in another."));
  });
  connect(gallery_, &ViewGallery::jointDragged, this, &JointCorrectionTool::drag);
  connect(gallery_, &ViewGallery::pointPicked, this, &JointCorrectionTool::pick);
}

bool JointCorrectionTool::start(const QString& source) {
  const std::optional<FrameAnnotation> a = started(source);
  if (a) document_->annotations()->change(document_->frameIndex(), *a, tr("Start Correction from %1").arg(source));
  return a.has_value();
}

std::optional<FrameAnnotation> JointCorrectionTool::started(const QString& source) {
  if (!document_->isOpen()) return std::nullopt;
  AnnotationDocument* annotations = document_->annotations();
  const int index = document_->frameIndex();
  const JointLayout& layout = JointLayout::byName(annotations->set().jointLayout);
  std::optional<Eigen::MatrixX3d> joints;
  if (source == "fused") {
    const FrameAnalysis* a = document_->currentAnalysis();
    if (!a) {
      emit document_->problem(tr("Frame %1 has no estimate yet to start from.").arg(index + 1));
      return std::nullopt;
    }
    joints = select(*a, document_->selectionOptions()).xyzMm;
  } else if (source == "truth") {
    const DepthFrame& frame = document_->frame();
    if (!frame.groundTruthXyzMm || frame.layoutName != layout.name) {
      emit document_->problem(
          tr("Frame %1 has no ground truth in the %2 layout.").arg(index + 1).arg(QString::fromStdString(layout.name)));
      return std::nullopt;
    }
    joints = *frame.groundTruthXyzMm;
  } else {
    if (index == 0 || !annotations->frame(index - 1).jointsXyzMm) {
      emit document_->problem(tr("The previous frame has no corrected joints to copy."));
      return std::nullopt;
    }
    joints = annotations->frame(index - 1).jointsXyzMm;
  }
  FrameAnnotation a = annotations->frame(index);
  a.jointsXyzMm = joints;
  a.visible.assign(static_cast<size_t>(layout.jointCount()), true);
  if (source == "previous") a.visible = annotations->frame(index - 1).visible;
  a.jointsFrom = source.toStdString();
  return a;
}

void JointCorrectionTool::drag(int view, int joint, const Eigen::Vector2d& uvCrop, bool finished) {
  AnnotationDocument* annotations = document_->annotations();
  const int index = document_->frameIndex();
  const FrameAnalysis* analysis = document_->currentAnalysis();
  FrameAnnotation a = annotations->frame(index);
  if (!analysis || !a.jointsXyzMm || !gallery_->geometry()) return;
  const ViewGeometry& geometry = *gallery_->geometry();
  Eigen::Vector3d uvd = geometry.originalXyzToCrop(view, a.jointsXyzMm->row(joint).transpose());
  uvd.head<2>() = uvCrop;
  if (panel_->snapToSurface()) {
    if (const std::optional<double> depth = SurfaceSnap::normalizedDepthNear(*analysis, view, uvCrop)) uvd.z() = *depth;
  }
  a.jointsXyzMm->row(joint) = geometry.cropToOriginalXyz(view, uvd).transpose();
  const JointLayout& layout = JointLayout::byName(annotations->set().jointLayout);
  annotations->change(index, a, tr("Move %1").arg(JointNames::display(layout.jointNames[static_cast<size_t>(joint)])),
                      QString("drag:%1").arg(dragSerial_));
  panel_->selectJoint(joint);
  if (finished) ++dragSerial_;  // the next drag is its own undo step
}

void JointCorrectionTool::pick(int view, const Eigen::Vector2d& uvCrop) {
  const int joint = panel_->selectedJoint();
  if (!gallery_->geometry() || joint < 0) {
    panel_->setStatus(tr("Select the joint to place in the table first."));
    return;
  }
  const Ray ray = gallery_->geometry()->viewRay(view, uvCrop);
  if (!firstPick_ || firstPickView_ == view) {
    firstPick_ = ray;
    firstPickView_ = view;
    panel_->setStatus(tr("View %1 picked. Now click the same joint in another view.").arg(view));
    return;
  }
  Eigen::Vector3d point;
  try {
    point = RayTriangulation::closestPoint({*firstPick_, ray});
  } catch (const Error& e) {
    panel_->setStatus(QString::fromStdString(e.what()));
    firstPick_.reset();
    return;
  }
  const double gap = 2 * RayTriangulation::distance(ray, point);
  AnnotationDocument* annotations = document_->annotations();
  const int index = document_->frameIndex();
  FrameAnnotation a = annotations->frame(index);
  const JointLayout& layout = JointLayout::byName(annotations->set().jointLayout);
  if (!a.jointsXyzMm) {  // placing the first joint of a frame: the others start at the estimate, in the same step
    const std::optional<FrameAnnotation> fused = started("fused");
    if (!fused) return;
    a = *fused;
  }
  const QString name = JointNames::display(layout.jointNames[static_cast<size_t>(joint)]);
  a.jointsXyzMm->row(joint) = point.transpose();
  const int firstView = firstPickView_;  // ending the placement below forgets it
  annotations->change(index, a, tr("Place %1 from Views %2 and %3").arg(name).arg(firstView).arg(view));
  firstPick_.reset();
  panel_->setPlacing(false);
  panel_->setStatus(tr("Placed %1 where the rays of views %2 and %3 meet (%4 mm apart).")
                        .arg(name)
                        .arg(firstView)
                        .arg(view)
                        .arg(gap, 0, 'f', 1));
}

}  // namespace hv::widgets
