// Each stage's picture is drawn from data the studio already holds: nothing is recomputed.
#include "hv/widgets/PipelineStrip.h"

#include "hv/core/DepthColourMap.h"
#include "hv/core/HandCrop.h"
#include "hv/widgets/KeptViews.h"
#include "hv/widgets/StudioDocument.h"

#include <QButtonGroup>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace hv::widgets {

namespace {
// Marked for lupdate, translated where shown (tr(kNames[s])).
const char* const kNames[] = {QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Depth"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Crop"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Point cloud"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Virtual cameras"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Rendered views"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Per-view poses"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Confidences"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Top-N"),
                              QT_TRANSLATE_NOOP("hv::widgets::PipelineStrip", "Fused pose")};

QImage depthImage(const float* depth, int width, int height, float nearMm, float farMm) {
  QImage image(width, height, QImage::Format_RGB32);
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < width; ++x) {
      const float d = depth[y * width + x];
      if (d <= 0) {
        row[x] = qRgb(38, 40, 44);
        continue;
      }
      const auto c = depthColour((d - nearMm) / std::max(1.0f, farMm - nearMm));
      row[x] = qRgb(c[0], c[1], c[2]);
    }
  }
  return image;
}
}  // namespace

QString PipelineStrip::explanation(int stage) {
  switch (stage) {
    case Depth:
      return tr("The sensor's depth image: every pixel is a distance in millimetres (dark: no measurement).");
    case Crop:
      return tr(
          "A cube around the hand centre is cut out and resized to 176 \u00d7 176 pixels: the only input the rest "
          "sees.");
    case PointCloud:
      return tr("The crop's pixels become 3D points in the camera's space (shown in the scene).");
    case Cameras:
      return tr(
          "25 virtual cameras on a sphere around the hand, ±60° in elevation and azimuth, look at it from other "
          "sides.");
    case Views:
      return tr(
          "The points are re-rendered from each virtual camera with a z-buffer: 25 new depth images (the gallery).");
    case Poses:
      return tr(
          "The A2J network estimates the 3D joints in every view; each view's joints are rotated back to the camera.");
    case Confidences:
      return tr(
          "A confidence network scores the views: the teacher from all 25 views' features, the light student from the "
          "crop alone.");
    case TopN:
      return tr("The N most confident views are kept; their softmax weights decide how much each counts.");
    case Fused:
      return tr("The kept views' joints are averaged with those weights into one 3D pose.");
    default:
      return {};
  }
}

PipelineStrip::PipelineStrip(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("pipelineStrip");
  auto* layout = new QVBoxLayout(this);
  // The stages wrap onto more rows where one row would be wider than the strip (large type, Chinese).
  rows_ = new QVBoxLayout;
  rows_->setSpacing(2);
  buttons_ = new QButtonGroup(this);
  buttons_->setExclusive(true);
  for (int s = 0; s < StageCount; ++s) {
    auto* b = new QToolButton(this);
    b->setObjectName(QString("stage%1").arg(s));
    b->setText((s > 0 ? QString::fromUtf8("\u2192 ") : QString()) + tr(kNames[s]));
    b->setCheckable(true);
    b->setToolTip(explanation(s));
    buttons_->addButton(b, s);
  }
  layout->addLayout(rows_);
  auto* body = new QHBoxLayout;
  image_ = new QLabel(this);
  image_->setObjectName("stagePicture");
  image_->setAlignment(Qt::AlignCenter);
  // The picture takes the height the text leaves it (fitPicture) and asks for none: the strip's height is
  // its buttons' and its text's, which the dock makes room for; the picture never pushes it past the dock.
  image_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Ignored);
  image_->installEventFilter(this);
  text_ = new QLabel(this);
  text_->setObjectName("stageText");
  text_->setWordWrap(true);
  text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  body->addWidget(image_);
  body->addWidget(text_, 1);
  layout->addLayout(body);
  connect(buttons_, &QButtonGroup::idClicked, this, &PipelineStrip::showStage);
  buttons_->button(Depth)->setChecked(true);
  fitToFont();
  connect(document_, &StudioDocument::frameChanged, this, &PipelineStrip::refreshFrame);
  connect(document_, &StudioDocument::analysisReady, this, [this](int index) {
    if (index == document_->frameIndex()) refreshAnalysis();
  });
  connect(document_, &StudioDocument::selectionChanged, this, &PipelineStrip::refreshAnalysis);
  refresh();
}

void PipelineStrip::fitToFont() {
  rowOf_.clear();
  layOutButtons();
  fitPicture();
  if (!picture_.isNull()) refresh();
}

QSize PipelineStrip::largestPicture() const {
  // It grows with the type (presenter mode) and keeps the confidence plot's 4:3.
  const int width = std::clamp(14 * fontMetrics().height(), 176, 600);
  return {width, width * 3 / 4};
}

void PipelineStrip::fitPicture() {
  // As tall as the row under the buttons, up to the largest picture; as wide as its 4:3 at that height.
  const QMargins m = layout()->contentsMargins();
  const int rows = rowOf_.empty() ? 1 : *std::max_element(rowOf_.begin(), rowOf_.end()) + 1;
  const int top =
      m.top() + rows * buttons_->button(0)->sizeHint().height() + (rows - 1) * rows_->spacing() + layout()->spacing();
  const int height = std::clamp(this->height() - top - m.bottom(), 0, largestPicture().height());
  if (image_->width() != height * 4 / 3) image_->setFixedWidth(height * 4 / 3);
}

bool PipelineStrip::eventFilter(QObject* watched, QEvent* event) {
  if (watched == image_ && event->type() == QEvent::Resize) showPicture();
  return QWidget::eventFilter(watched, event);
}

void PipelineStrip::showPicture() {
  image_->setPixmap(
      picture_.isNull() || image_->width() < 8 || image_->height() < 8
          ? QPixmap()
          : QPixmap::fromImage(picture_.scaled(image_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

void PipelineStrip::layOutButtons() {
  // Row by row, as many stages as fit in the strip's width.
  // Before the strip is shown its width means nothing: it will span the window, as under the scene.
  const int width = isVisible() ? contentsRect().width() : window()->width();
  const int spacing = 4, available = std::max(1, width - 24);
  std::vector<int> rowOf(StageCount);
  int row = 0, used = 0;
  for (int s = 0; s < StageCount; ++s) {
    const int w = buttons_->button(s)->sizeHint().width();
    if (used > 0 && used + spacing + w > available) ++row, used = 0;
    used += (used > 0 ? spacing : 0) + w;
    rowOf[static_cast<size_t>(s)] = row;
  }
  if (rowOf == rowOf_) return;
  rowOf_ = rowOf;
  while (QLayoutItem* item = rows_->takeAt(0)) delete item;  // the row layouts; the buttons stay
  QHBoxLayout* line = nullptr;
  for (int s = 0; s < StageCount; ++s) {
    if (!line || (s > 0 && rowOf[static_cast<size_t>(s)] != rowOf[static_cast<size_t>(s - 1)])) {
      if (line) line->addStretch(1);
      line = new QHBoxLayout;
      line->setSpacing(spacing);
      rows_->addLayout(line);
    }
    line->addWidget(buttons_->button(s));
  }
  line->addStretch(1);
}

void PipelineStrip::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  layOutButtons();
  if (stale_) refreshFrame();
}

void PipelineStrip::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  layOutButtons();
  fitPicture();
}

void PipelineStrip::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::FontChange) fitToFont();
}

void PipelineStrip::refreshFrame() {
  // Hidden (the teaching dock is closed unless asked for): the frame is drawn when the strip is shown,
  // not on every frame playback steps through.
  stale_ = !isVisible();
  if (stale_) return;
  depthPicture_ = QImage();
  if (document_->isOpen()) {
    const DepthFrame* frame = &document_->frame();
    float nearMm = 1e9f, farMm = 0;
    for (float d : frame->depthMm) {
      if (d > 0) nearMm = std::min(nearMm, d), farMm = std::max(farMm, d);
    }
    depthPicture_ = depthImage(frame->depthMm.data(), frame->width(), frame->height(), nearMm, farMm);
    depthDetail_ = tr("%1 \u00d7 %2 pixels, %3\u2013%4 mm")
                       .arg(frame->width())
                       .arg(frame->height())
                       .arg(nearMm, 0, 'f', 0)
                       .arg(farMm, 0, 'f', 0);
  }
  refreshAnalysis();
}

void PipelineStrip::refreshAnalysis() {
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  const FrameAnalysis* analysis = document_->currentAnalysis();
  crop_.reset();
  estimate_.reset();
  confidence_.clear();
  estimate_ = document_->currentEstimate();
  if (analysis) crop_ = analysis->crop;
  if (analysis && estimate_) confidence_ = StudioDocument::confidences(*analysis, document_->selectionOptions());
  refresh();
}

void PipelineStrip::showStage(int stage) {
  stage_ = std::clamp(stage, 0, StageCount - 1);
  buttons_->button(stage_)->setChecked(true);
  refresh();
  emit stageChosen(stage_);
}

void PipelineStrip::refresh() {
  QString detail;
  picture_ = QImage();
  const bool analysed = crop_ && estimate_;
  if (stage_ == Depth && !depthPicture_.isNull()) {
    picture_ = depthPicture_;
    detail = depthDetail_;
  } else if (stage_ == Crop && crop_) {
    const HandCrop& crop = *crop_;
    picture_ = depthImage(crop.depthMm.data(), HandCrop::kSize, HandCrop::kSize,
                          static_cast<float>(crop.centreUvd.z() - crop.cubeMm.z() / 2),
                          static_cast<float>(crop.centreUvd.z() + crop.cubeMm.z() / 2));
    detail = tr("centre at pixel (%1, %2), %3 mm away; cube %4 mm; %5 hand pixels")
                 .arg(crop.centreUvd.x(), 0, 'f', 1)
                 .arg(crop.centreUvd.y(), 0, 'f', 1)
                 .arg(crop.centreUvd.z(), 0, 'f', 0)
                 .arg(crop.cubeMm.x(), 0, 'f', 0)
                 .arg(crop.validPixels);
  } else if (stage_ == Confidences && analysed && !confidence_.empty()) {
    picture_ = QImage(264, 198, QImage::Format_RGB32);
    picture_.fill(QColor(28, 29, 32));
    QPainter p(&picture_);
    const double best = *std::max_element(confidence_.begin(), confidence_.end());
    const double w = 250.0 / confidence_.size();
    for (size_t v = 0; v < confidence_.size(); ++v) {
      const bool kept = std::count(estimate_->views.begin(), estimate_->views.end(), static_cast<int>(v)) > 0;
      const double h = 170 * confidence_[v] / std::max(1e-12, best);
      p.fillRect(QRectF(7 + v * w, 185 - h, std::max(1.0, w - 2), h),
                 kept ? QColor(255, 200, 40) : QColor(90, 200, 255));
    }
    p.setPen(QColor(200, 200, 200));
    p.drawText(QRect(0, 186, 264, 12), Qt::AlignCenter, tr("views 0…24 (gold: kept)"));
    detail = tr("highest: view %1 with %2%")
                 .arg(std::max_element(confidence_.begin(), confidence_.end()) - confidence_.begin())
                 .arg(100 * best, 0, 'f', 1);
  } else if ((stage_ == TopN || stage_ == Fused) && analysed) {
    const QString views = KeptViews::brief(*estimate_);
    detail =
        stage_ == TopN
            ? tr("kept: %1").arg(views)
            : tr("%1 joints from views %2 (the thick skeleton in the scene)").arg(estimate_->xyzMm.rows()).arg(views);
  } else if (!analysed && stage_ >= Views) {
    detail = tr("(the frame is not analysed yet)");
  }
  showPicture();
  image_->setVisible(!picture_.isNull());
  text_->setText(tr("<b>%1</b> \u00b7 %2<br><span style='color:gray'>%3</span>")
                     .arg(tr(kNames[stage_]), explanation(stage_), detail));
}

}  // namespace hv::widgets
