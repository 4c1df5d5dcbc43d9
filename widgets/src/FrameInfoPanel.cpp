// The frame dock's text.
#include "hv/widgets/FrameInfoPanel.h"

#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"

#include <QRegularExpression>

namespace hv::widgets {

FrameInfoPanel::FrameInfoPanel(StudioDocument* document, const SceneView* scene, QWidget* parent)
    : QLabel(tr("No recording open."), parent), document_(document), scene_(scene) {
  setObjectName("frameInfo");
  setAlignment(Qt::AlignTop | Qt::AlignLeft);
  setMargin(8);
  setWordWrap(true);
  // After the scene's own slot (connected first): the point count is the frame's.
  connect(document_, &StudioDocument::frameChanged, this, &FrameInfoPanel::refresh);
  connect(document_, &StudioDocument::analysisReady, this, &FrameInfoPanel::refresh);
  connect(document_, &StudioDocument::analysisFailed, this, &FrameInfoPanel::refresh);
}

void FrameInfoPanel::refresh() {
  if (!document_->isOpen()) return;
  const DepthFrame& frame = document_->frame();
  QString hand;
  if (const FrameAnalysis* a = document_->currentAnalysis()) {
    hand = tr("hand at u %1, v %2, %3 mm")
               .arg(a->crop.centreUvd.x(), 0, 'f', 1)
               .arg(a->crop.centreUvd.y(), 0, 'f', 1)
               .arg(a->crop.centreUvd.z(), 0, 'f', 0);
  } else {
    const QString failure = document_->analysisFailure(document_->frameIndex());
    hand = failure.isEmpty() ? tr("locating the hand\u2026") : failure;
  }
  // People count frames from 1, the recordings' own frame names from 0: the name is shown only where it
  // says something else (a file's name), so that one frame never carries two numbers.
  const QString recordingName = QString::fromStdString(document_->recording()->name());
  QString frameName = QString::fromStdString(frame.name);
  if (frameName.contains(QRegularExpression("\\bframe \\d+")) || frameName == recordingName) frameName.clear();
  setText(tr("<b>%1</b><br>frame %8 of %9 (PgUp/PgDn)<br>%2 \u00d7 %3 pixels<br>camera fx %4, fy %5<br>"
             "%6 points<br>%7")
              .arg(frameName.isEmpty()
                       ? recordingName.toHtmlEscaped()
                       : tr("%1 \u00b7 %2").arg(recordingName.toHtmlEscaped(), frameName.toHtmlEscaped()))
              .arg(frame.width())
              .arg(frame.height())
              .arg(frame.intrinsics.fx)
              .arg(frame.intrinsics.fy)
              .arg(scene_->pointCount())
              .arg(hand)
              .arg(document_->frameIndex() + 1)
              .arg(document_->frameCount()));
}

}  // namespace hv::widgets
