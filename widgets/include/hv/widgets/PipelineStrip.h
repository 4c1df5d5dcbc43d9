// Teaching mode: the method as a strip of stages (depth -> crop -> point cloud -> virtual cameras ->
// rendered views -> per-view poses -> confidences -> top-N -> fused pose); a click on a stage shows what
// it produced for the current frame, with one sentence on what it does.
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ViewSelection.h"

#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

class QButtonGroup;
class QVBoxLayout;
class QLabel;

namespace hv::widgets {

class StudioDocument;

class PipelineStrip : public QWidget {
  Q_OBJECT

 public:
  enum Stage { Depth, Crop, PointCloud, Cameras, Views, Poses, Confidences, TopN, Fused, StageCount };
  // Shows the document's current frame and, once analysed, its analysis under the selection options.
  explicit PipelineStrip(StudioDocument* document, QWidget* parent = nullptr);
  void showStage(int stage);
  int stage() const { return stage_; }
  static QString explanation(int stage);
  QImage picture() const { return picture_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void changeEvent(QEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  // Stages whose product lives elsewhere in the window (the scene, the gallery) ask for it to be shown.
  void stageChosen(int stage);

 private:
  void refreshFrame();
  void refreshAnalysis();
  void refresh();
  void fitToFont();
  void layOutButtons();
  QSize largestPicture() const;
  void fitPicture();
  void showPicture();  // the stage's picture scaled into the room it has
  StudioDocument* document_;
  QButtonGroup* buttons_;
  QVBoxLayout* rows_;
  std::vector<int> rowOf_;  // each stage's row of buttons
  QLabel* image_;
  QLabel* text_;
  int stage_ = Depth;
  bool stale_ = true;  // the document may have changed while the strip was hidden
  QImage picture_;
  // Copies, not pointers: the analysis cache may drop the frame's analysis while the strip shows it.
  QImage depthPicture_;
  QString depthDetail_;
  std::optional<HandCrop> crop_;
  std::optional<Estimate> estimate_;
  std::vector<double> confidence_;
};

}  // namespace hv::widgets
