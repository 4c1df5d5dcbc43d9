// The frame dock's text.
#include "hv/widgets/FrameInfoPanel.h"

#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"

#include <QFileInfo>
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

QString FrameInfoPanel::centreBy() const {
  if (!document_->isOpen()) return {};
  // As RecordingAnalyzer centres a frame: the ground-truth rule where the frame has ground truth and the
  // locator allows it, the centre file's line, else the automatic locator (refined when the model can).
  if (document_->handSeeded(document_->frameIndex())) return "seed";
  const DepthFrame& frame = document_->frame();
  const RecordingAnalyzerOptions& options = document_->analyzerOptions();
  const bool truth = frame.groundTruthXyzMm && !frame.layoutName.empty();
  if (truth && (options.locator == LocatorMode::Default || options.locator == LocatorMode::GroundTruth)) return "gt";
  if (options.locator == LocatorMode::File) return "file";
  return document_->bundle().centreRefiner() ? "refined" : "depth";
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
    const QString by = centreBy();
    QString locator;
    if (by == "gt")
      locator = tr("crop centred on the ground truth");
    else if (by == "seed")
      locator = tr("crop centred on the hand where you clicked");
    else if (by == "file")
      locator = tr("crop centred by the centre file %1")
                    .arg(QFileInfo(QString::fromStdString(document_->analyzerOptions().centreFile)).fileName());
    else if (by == "refined")
      locator = tr("crop centred automatically (from depth, refined by the model)");
    else
      locator = tr("crop centred automatically (from depth)");
    // Where the ground truth is known but did not place the crop: how far the crop's centre is from it.
    if (by != "gt" && frame.groundTruthXyzMm && !frame.layoutName.empty()) {
      const Eigen::Vector3d truthUvd = HandLocator::fromGroundTruth(frame, JointLayout::byName(frame.layoutName));
      const double offMm = (frame.intrinsics.uvdToXyz(a->crop.centreUvd) - frame.intrinsics.uvdToXyz(truthUvd)).norm();
      locator += tr(", %1 mm from the ground truth's centre").arg(offMm, 0, 'f', 1);
    }
    hand += "<br>" + locator;
  } else {
    const QString failure = document_->analysisFailure(document_->frameIndex());
    hand = failure.isEmpty() ? tr("locating the hand\u2026") : failure;
  }
  // People count frames from 1, the recordings' own frame names from 0: the name is shown only where it
  // says something else (a file's name), so that one frame never carries two numbers.
  const QString recordingName = QString::fromStdString(document_->recording()->name());
  QString frameName = QString::fromStdString(frame.name);
  if (frameName.contains(QRegularExpression("\\bframe \\d+")) || frameName == recordingName) frameName.clear();
  // Where the hand is and what placed the crop there come before the recording's fixed facts.
  setText(tr("<b>%1</b><br>frame %8 of %9 (PgUp/PgDn)<br>%7<br>%2 \u00d7 %3 pixels<br>camera fx %4, fy %5<br>"
             "%6 points")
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
