// The frame dock's text.
#include "hv/widgets/FrameInfoPanel.h"

#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"

#include <QAbstractTextDocumentLayout>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>

#include <cmath>

namespace hv::widgets {

FrameInfoPanel::FrameInfoPanel(StudioDocument* document, const SceneView* scene, QWidget* parent)
    : QLabel(tr("No recording open."), parent), document_(document), scene_(scene) {
  setObjectName("frameInfo");
  setAlignment(Qt::AlignTop | Qt::AlignLeft);
  // Less above and below than beside: at 640 pixels of height every line of the right column counts.
  setContentsMargins(8, 4, 8, 4);
  setWordWrap(true);
  setToolTip(tr("PgUp, PgDn: the previous, the next frame"));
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

int FrameInfoPanel::layOut(QTextDocument& doc, const QString& html, int width) const {
  doc.setDefaultFont(font());
  doc.setDocumentMargin(0);
  doc.setHtml(html);
  const QMargins m = contentsMargins();
  const int frame = 2 * frameWidth();
  doc.setTextWidth(std::max(1, width - frame - m.left() - m.right()));
  return frame + m.top() + m.bottom();
}

int FrameInfoPanel::essentialHeightForWidth(int width) const {
  QTextDocument doc;
  const int around = layOut(doc, essential_.isEmpty() ? text() : essential_, width);
  return static_cast<int>(std::ceil(doc.size().height())) + around;
}

int FrameInfoPanel::wholeLinesHeight(int width, int atMost) const {
  QTextDocument doc;
  const int around = layOut(doc, text(), width);
  if (static_cast<int>(std::ceil(doc.size().height())) + around <= atMost) return atMost;  // all of it fits
  // Text starts below the top margin; the bottom margin may be cut with the rest.
  const int top = frameWidth() + contentsMargins().top();
  int best = top;
  for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
    const QTextLayout* layout = block.layout();
    const qreal y = doc.documentLayout()->blockBoundingRect(block).top();
    for (int i = 0; i < layout->lineCount(); ++i) {
      const int end = top + static_cast<int>(std::ceil(y + layout->lineAt(i).rect().bottom()));
      if (end <= atMost) best = end;
    }
  }
  return best;
}

void FrameInfoPanel::refresh() {
  if (!document_->isOpen()) return;
  const DepthFrame& frame = document_->frame();
  QString hand, locator;
  if (const FrameAnalysis* a = document_->currentAnalysis()) {
    hand = tr("hand at u %1, v %2, %3 mm")
               .arg(a->crop.centreUvd.x(), 0, 'f', 1)
               .arg(a->crop.centreUvd.y(), 0, 'f', 1)
               .arg(a->crop.centreUvd.z(), 0, 'f', 0) +
           "<br>";
    const QString by = centreBy();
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
  } else {
    const QString failure = document_->analysisFailure(document_->frameIndex());
    locator = failure.isEmpty() ? tr("locating the hand\u2026") : failure;
  }
  // People count frames from 1, the recordings' own frame names from 0: the name is shown only where it
  // says something else (a file's name), so that one frame never carries two numbers.
  const QString recordingName = QString::fromStdString(document_->recording()->name());
  QString frameName = QString::fromStdString(frame.name);
  if (frameName.contains(QRegularExpression("\\bframe \\d+")) || frameName == recordingName) frameName.clear();
  // Which frame this is and what placed the crop come first and are always in view
  // (essentialHeightForWidth); where exactly the hand is and the recording's fixed facts may scroll.
  essential_ =
      tr("<b>%1</b><br>frame %2 of %3<br>%4")
          .arg(frameName.isEmpty() ? recordingName.toHtmlEscaped()
                                   : tr("%1 \u00b7 %2").arg(recordingName.toHtmlEscaped(), frameName.toHtmlEscaped()))
          .arg(document_->frameIndex() + 1)
          .arg(document_->frameCount())
          .arg(locator);
  setText(essential_ + "<br>" + hand +
          tr("%1 \u00d7 %2 pixels<br>camera fx %3, fy %4<br>%5 points")
              .arg(frame.width())
              .arg(frame.height())
              .arg(frame.intrinsics.fx)
              .arg(frame.intrinsics.fy)
              .arg(scene_->pointCount()));
}

}  // namespace hv::widgets
