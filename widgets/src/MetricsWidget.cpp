// The metrics dock's two charts, on VTK's Charts module.
#include "hv/widgets/MetricsWidget.h"

#include "hv/core/JointLayout.h"
#include "hv/widgets/JointNames.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <fontconfig/fontconfig.h>
#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkCallbackCommand.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotBar.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkTooltipItem.h>
#include <QEvent>
#include <QFontInfo>
#include <QFontMetrics>
#include <QLabel>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace hv::widgets {
namespace {
// Whether `text` holds Chinese, Japanese or Korean characters (or their full-width punctuation).
bool hasCjk(const QString& text) {
  for (const QChar c : text) {
    const char16_t u = c.unicode();
    if ((u >= 0x2e80 && u <= 0x9fff) || (u >= 0xac00 && u <= 0xd7af) || (u >= 0xf900 && u <= 0xfaff) ||
        (u >= 0xff00 && u <= 0xffef))
      return true;
  }
  return false;
}

// A font file with Chinese glyphs, as fontconfig picks one for Chinese text (Noto Sans CJK, WenQuanYi,
// Droid Sans Fallback, ...); empty when none is installed. VTK draws text with FreeType from its own
// Latin fonts, which have none: without this the Chinese axis titles come out empty.
const std::string& cjkFontFile() {
  static const std::string file = [] {
    std::string path;
    if (!FcInit()) return path;
    FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(":lang=zh-cn"));
    FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result;
    if (FcPattern* match = FcFontMatch(nullptr, pattern, &result)) {
      FcChar8* name = nullptr;
      FcCharSet* glyphs = nullptr;
      // fontconfig answers with its best font even when none has Chinese: the glyphs are checked.
      if (FcPatternGetString(match, FC_FILE, 0, &name) == FcResultMatch &&
          FcPatternGetCharSet(match, FC_CHARSET, 0, &glyphs) == FcResultMatch && FcCharSetHasChar(glyphs, 0x8bef) &&
          FcCharSetHasChar(glyphs, 0x5747))
        path = reinterpret_cast<const char*>(name);
      FcPatternDestroy(match);
    }
    FcPatternDestroy(pattern);
    return path;
  }();
  return file;
}

// `cjk`: the text drawn with it may hold Chinese (VTK's own font then has no glyphs for it); `px`: its
// size in the render window's pixels.
void styleText(vtkTextProperty* text, bool cjk, int px, bool bold = false) {
  text->SetColor(0.86, 0.87, 0.9);
  text->SetFontSize(px);
  text->SetBold(bold);
  if (cjk && !cjkFontFile().empty()) {
    text->SetFontFamily(VTK_FONT_FILE);
    text->SetFontFile(cjkFontFile().c_str());
  } else {
    text->SetFontFamilyToArial();
  }
}

void styleAxis(vtkAxis* axis, const QString& title, bool cjk, int px) {
  axis->SetTitle(title.toStdString());
  styleText(axis->GetLabelProperties(), cjk, px);
  styleText(axis->GetTitleProperties(), cjk, px);
  axis->GetPen()->SetColor(150, 152, 160);
  axis->GetGridPen()->SetColor(58, 60, 66);
  axis->SetBehavior(vtkAxis::FIXED);
}

void styleChart(vtkChartXY* chart, bool cjk, int px) {
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetLabelSize(px);
  styleText(legend->GetLabelProperties(), cjk, px);
  legend->GetBrush()->SetColor(36, 37, 42, 230);
  legend->GetPen()->SetColor(90, 92, 100);
  vtkTooltipItem* tip = chart->GetTooltip();
  styleText(tip->GetTextProperties(), cjk, px);
  tip->GetTextProperties()->SetColor(1, 1, 1);
  tip->GetBrush()->SetColor(20, 20, 24, 235);
  tip->GetPen()->SetColor(200, 200, 200);
}

// Hosts `chart` in `view`: its scene drawn by the renderer, the mouse driving the scene (hover, tooltips).
void host(VtkViewWidget* view, vtkContextActor* actor, vtkChartXY* chart, vtkContextInteractorStyle* style) {
  view->renderer()->SetBackground(28 / 255.0, 29 / 255.0, 32 / 255.0);
  actor->GetScene()->AddItem(chart);
  actor->GetScene()->SetRenderer(view->renderer());
  view->renderer()->AddActor(actor);
  style->SetScene(actor->GetScene());
  view->renderWindow()->GetInteractor()->SetInteractorStyle(style);
  // The style renders a scene that hovering changed (the tooltip) on a VTK timer, which our interactor
  // never fires: the widget repaints for it instead.
  vtkNew<vtkCallbackCommand> repaint;
  repaint->SetClientData(view);
  repaint->SetCallback(
      [](vtkObject*, unsigned long, void* view, void*) { static_cast<VtkViewWidget*>(view)->update(); });
  actor->GetScene()->AddObserver(vtkCommand::ModifiedEvent, repaint);
}

vtkSmartPointer<vtkFloatArray> column(const char* name, vtkIdType rows) {
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(rows);
  return a;
}
}  // namespace

MetricsWidget::MetricsWidget(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("metrics");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  title_ = new QLabel(this);
  title_->setObjectName("metricsTitle");
  title_->setWordWrap(true);
  title_->setTextFormat(Qt::RichText);
  layout->addWidget(title_);
  stack_ = new QStackedWidget(this);
  empty_ = new QLabel(
      tr("Analyse the recording (Timeline \u203a Analyse All) to see per-joint errors and the success curve."), stack_);
  empty_->setAlignment(Qt::AlignCenter);
  empty_->setWordWrap(true);
  stack_->addWidget(empty_);
  tabs_ = new QTabWidget(stack_);
  tabs_->setObjectName("metricsTabs");
  tabs_->setDocumentMode(true);
  jointView_ = new VtkViewWidget(tabs_);
  jointView_->setObjectName("jointErrorChart");
  successView_ = new VtkViewWidget(tabs_);
  successView_->setObjectName("successChart");
  tabs_->addTab(jointView_, tr("Error per joint"));
  tabs_->addTab(successView_, tr("Success curve"));
  stack_->addWidget(tabs_);
  layout->addWidget(stack_, 1);
  host(jointView_, jointActor_, joints_, jointStyle_);
  jointView_->installEventFilter(this);
  host(successView_, successActor_, success_, successStyle_);
  joints_->SetBarWidthFraction(0.8f);
  styleTexts();
  success_->SetShowLegend(true);
  success_->GetAxis(vtkAxis::BOTTOM)->SetRange(0, kMaxThresholdMm);
  success_->GetAxis(vtkAxis::LEFT)->SetRange(0, 100);
  {
    vtkNew<vtkDoubleArray> at;
    vtkNew<vtkStringArray> labels;
    for (int t = 0; t <= kMaxThresholdMm; t += 20) at->InsertNextValue(t), labels->InsertNextValue(std::to_string(t));
    success_->GetAxis(vtkAxis::BOTTOM)->SetCustomTickPositions(at, labels);
    vtkNew<vtkDoubleArray> percent;
    vtkNew<vtkStringArray> percentLabels;
    for (int p = 0; p <= 100; p += 25)
      percent->InsertNextValue(p), percentLabels->InsertNextValue(std::to_string(p) + " %");
    success_->GetAxis(vtkAxis::LEFT)->SetCustomTickPositions(percent, percentLabels);
  }
  // A success curve rises from the bottom left to the top right, and a good one reaches the top early:
  // the bottom right is the corner no curve runs through.
  success_->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  success_->GetLegend()->SetVerticalAlignment(vtkChartLegend::BOTTOM);
  // Bars leave no corner free: their legend is the title's, above the chart, in the series' colours.
  joints_->SetShowLegend(false);

  connect(document_, &StudioDocument::sweepChanged, this, &MetricsWidget::refresh);
  connect(document_, &StudioDocument::selectionChanged, this, &MetricsWidget::refresh);
  connect(document_, &StudioDocument::modelChanged, this, &MetricsWidget::refresh);
  connect(document_, &StudioDocument::comparisonsChanged, this, &MetricsWidget::refresh);
  refresh();
}

MetricsWidget::~MetricsWidget() = default;

vtkChartXY* MetricsWidget::jointChart() const { return joints_; }
vtkChartXY* MetricsWidget::successChart() const { return success_; }

QColor MetricsWidget::oursColour() { return {90, 200, 255}; }

QColor MetricsWidget::comparisonColour(int index) {
  static const QColor colours[] = {QColor(255, 150, 60), QColor(150, 230, 110), QColor(230, 110, 230),
                                   QColor(240, 220, 90), QColor(150, 150, 255)};
  return colours[index % 5];
}

// The charts' text is the size of the widget's type (presenter mode's larger one too), never under 9 pixels
// (as the scene's labels); VTK draws it in the render window's pixels, which are device pixels (--scale).
int MetricsWidget::typePx() const { return std::max(9, QFontInfo(font()).pixelSize()); }
int MetricsWidget::chartTextPx() const {
  return static_cast<int>(std::lround(typePx() * jointView_->devicePixelRatioF()));
}

void MetricsWidget::styleTexts() {
  errorAxisTitle_ = tr("mean error (mm)");
  const QString thresholdAxis = tr("error threshold (mm)"), shareAxis = tr("frames with every joint within it (%)");
  QString names;
  for (const Series& series : series_) names += series.name;
  const bool cjk = hasCjk(errorAxisTitle_ + thresholdAxis + shareAxis + tr("%l\n%y % of frames within %x mm") +
                          tr("%i\n%l: %y mm") + names);
  const int px = chartTextPx();
  if (cjk == cjk_ && px == textPx_) return;
  cjk_ = cjk;
  textPx_ = px;
  styleChart(joints_, cjk, px);
  styleChart(success_, cjk, px);
  for (int a : {vtkAxis::LEFT, vtkAxis::BOTTOM}) styleAxis(joints_->GetAxis(a), QString(), cjk, px);
  styleAxis(success_->GetAxis(vtkAxis::BOTTOM), thresholdAxis, cjk, px);
  styleAxis(success_->GetAxis(vtkAxis::LEFT), shareAxis, cjk, px);
}

QString MetricsWidget::toolTipText(vtkChartXY* chart) {
  vtkTooltipItem* tip = chart->GetTooltip();
  return tip && tip->GetVisible() ? QString::fromStdString(tip->GetText()) : QString();
}

void MetricsWidget::refresh() {
  const SelectionOptions options = document_->selectionOptions();
  series_.clear();
  jointNames_.clear();
  if (document_->pipeline())
    jointNames_ = JointNames::display(JointLayout::byName(document_->bundle().info().jointLayout).jointNames);
  const QString ours =
      QString::fromStdString(selectorName(options.selector)).toUpper() + "-" + QString::number(options.views);
  const std::optional<MethodEvaluation> evaluation =
      document_->pipeline() ? document_->sweep()->evaluation(options) : std::nullopt;
  if (evaluation) series_.push_back({tr("HandView %1").arg(ours), oursColour(), *evaluation});
  const std::vector<MethodEvaluation>& comparisons = document_->comparisons();
  for (size_t m = 0; m < comparisons.size(); ++m)
    series_.push_back(
        {QString::fromStdString(comparisons[m].name), comparisonColour(static_cast<int>(m)), comparisons[m]});
  QStringList title;
  auto swatch = [](const QColor& c) { return QString("<span style=\"color:%1\">\u25a0</span> ").arg(c.name()); };
  if (evaluation)
    title << swatch(oursColour()) +
                 (evaluation->frames == 1
                      ? tr("%1 over 1 frame: mean %2 mm").arg(ours).arg(evaluation->meanErrorMm, 0, 'f', 1)
                      : tr("%1 over %2 frames: mean %3 mm")
                            .arg(ours)
                            .arg(evaluation->frames)
                            .arg(evaluation->meanErrorMm, 0, 'f', 1))
                     .toHtmlEscaped();
  else if (!comparisons.empty())
    title << tr("Not analysed yet (Analyse All)").toHtmlEscaped();
  for (size_t m = 0; m < comparisons.size(); ++m)
    title << swatch(comparisonColour(static_cast<int>(m))) + tr("%1: mean %2 mm")
                                                                 .arg(QString::fromStdString(comparisons[m].name))
                                                                 .arg(comparisons[m].meanErrorMm, 0, 'f', 1)
                                                                 .toHtmlEscaped();
  styleTexts();
  title_->setText(title.join("<br>"));
  title_->setVisible(!title.isEmpty());
  stack_->setCurrentIndex(series_.empty() ? 0 : 1);
  rebuild();
}

bool MetricsWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched == jointView_ && event->type() == QEvent::Resize) {
    styleTexts();  // a window moved to a screen of another pixel ratio is resized there
    arrangeJoints();
  }
  return QWidget::eventFilter(watched, event);
}

void MetricsWidget::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() != QEvent::FontChange) return;
  styleTexts();
  arrangeJoints();
  joints_->Update();
  success_->Update();
  jointView_->update();
  successView_->update();
}

vtkAxis* MetricsWidget::jointNameAxis() const { return joints_->GetAxis(columns_ ? vtkAxis::BOTTOM : vtkAxis::LEFT); }
vtkAxis* MetricsWidget::jointErrorAxis() const { return joints_->GetAxis(columns_ ? vtkAxis::LEFT : vtkAxis::BOTTOM); }

double MetricsWidget::jointPosition(int joint) const {
  return columns_ ? joint : static_cast<double>(jointNames_.size()) - 1 - joint;
}

void MetricsWidget::arrangeJoints() {
  const int count = static_cast<int>(jointNames_.size());
  if (count == 0) return;
  // Rows (names beside the bars, read without turning the head) where every row is a line tall; else
  // columns with their names turned upright where every column is a line wide and the bars keep room
  // above the names; else every k-th name, whichever way names more joints (the tooltip names them all).
  const QFontMetrics metrics(font());
  int longest = 0;
  for (const std::string& name : jointNames_)
    longest = std::max(longest, metrics.horizontalAdvance(QString::fromStdString(name)));
  const int line = typePx() + 1;
  const double rowPx = std::max(1.0, (jointView_->height() - 3.5 * typePx()) / count);
  const double columnPx = std::max(1.0, (jointView_->width() - 4.5 * typePx()) / count);
  const int rowStep = std::max(1, static_cast<int>(std::ceil(line / rowPx)));
  const int columnStep = std::max(1, static_cast<int>(std::ceil(line / columnPx)));
  const bool roomAboveNames = jointView_->height() - longest - 2 * typePx() >= 6 * line;
  const bool columns = columnStep < rowStep && roomAboveNames;
  const int step = columns ? columnStep : rowStep;
  columns_ = columns;
  vtkAxis* names = jointNameAxis();
  vtkAxis* errors = jointErrorAxis();
  names->SetTitle("");
  errors->SetTitle(errorAxisTitle_.toStdString());
  names->SetGridVisible(false);
  errors->SetGridVisible(true);
  // Upright names (turned a quarter anticlockwise) end at their column's tick, under the axis, as the
  // rows' names end at theirs.
  names->GetLabelProperties()->SetOrientation(columns_ ? 90 : 0);
  names->GetLabelProperties()->SetJustificationToRight();
  names->GetLabelProperties()->SetVerticalJustificationToCentered();
  errors->GetLabelProperties()->SetOrientation(0);
  errors->GetLabelProperties()->SetJustification(columns_ ? VTK_TEXT_RIGHT : VTK_TEXT_CENTERED);
  errors->GetLabelProperties()->SetVerticalJustification(columns_ ? VTK_TEXT_CENTERED : VTK_TEXT_TOP);
  errors->SetCustomTickPositions(nullptr, nullptr);
  vtkNew<vtkDoubleArray> at;
  vtkNew<vtkStringArray> labels;
  for (int j = 0; j < count; j += step)
    at->InsertNextValue(jointPosition(j)), labels->InsertNextValue(jointNames_[static_cast<size_t>(j)]);
  names->SetCustomTickPositions(at, labels);
  names->SetRange(-0.6, static_cast<double>(count) - 0.4);
  errors->SetRange(0, worstJointErrorMm_ * 1.08);
  // The plots' positions are the rows' (joint 0 at the top) or the columns' (joint 0 at the left).
  for (vtkIdType p = 0; p < joints_->GetNumberOfPlots(); ++p) {
    auto* plot = vtkPlotBar::SafeDownCast(joints_->GetPlot(p));
    plot->SetOrientation(columns_ ? vtkPlotBar::VERTICAL : vtkPlotBar::HORIZONTAL);
    plot->SetInputData(plot->GetInput(), columns_ ? "column" : "row", ("series" + std::to_string(p)).c_str());
  }
  joints_->Update();
  jointView_->update();
}

void MetricsWidget::rebuild() {
  joints_->ClearPlots();
  success_->ClearPlots();
  if (series_.empty()) return;
  // Per joint: a bar per series (vtkChartXY sets bar plots side by side), at the joint's row (joint 0 at
  // the top) or column (joint 0 at the left), as arrangeJoints() chooses.
  const vtkIdType count = static_cast<vtkIdType>(jointNames_.size());
  vtkNew<vtkTable> bars;
  auto row = column("row", count), atColumn = column("column", count);
  for (vtkIdType j = 0; j < count; ++j)
    row->SetValue(j, static_cast<float>(count - 1 - j)), atColumn->SetValue(j, static_cast<float>(j));
  bars->AddColumn(row);
  bars->AddColumn(atColumn);
  vtkNew<vtkStringArray> names;
  for (const std::string& n : jointNames_) names->InsertNextValue(n);
  double worst = 1;
  for (size_t s = 0; s < series_.size(); ++s) {
    auto values = column(("series" + std::to_string(s)).c_str(), count);
    const std::vector<double>& e = series_[s].evaluation.perJointErrorMm;
    for (vtkIdType j = 0; j < count; ++j) {
      const double v = j < static_cast<vtkIdType>(e.size()) ? e[static_cast<size_t>(j)] : 0;
      values->SetValue(j, static_cast<float>(v));
      worst = std::max(worst, v);
    }
    bars->AddColumn(values);
  }
  for (size_t s = 0; s < series_.size(); ++s) {
    auto* plot = vtkPlotBar::SafeDownCast(joints_->AddPlot(vtkChart::BAR));
    plot->SetInputData(bars, "row", ("series" + std::to_string(s)).c_str());
    const QColor c = series_[s].colour;
    plot->SetColor(static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                   static_cast<unsigned char>(c.blue()), 255);
    plot->SetLabel(series_[s].name.toStdString());
    plot->SetIndexedLabels(names);
    plot->SetTooltipLabelFormat(tr("%i\n%l: %y mm").toStdString());
    plot->SetTooltipNotation(vtkAxis::FIXED_NOTATION);
    plot->SetTooltipPrecision(1);
  }
  worstJointErrorMm_ = worst;
  arrangeJoints();

  // Success curves: t = 0..80 mm, per cent of frames.
  vtkNew<vtkTable> curves;
  auto threshold = column("threshold", kMaxThresholdMm + 1);
  for (int t = 0; t <= kMaxThresholdMm; ++t) threshold->SetValue(t, static_cast<float>(t));
  curves->AddColumn(threshold);
  for (size_t s = 0; s < series_.size(); ++s) {
    auto share = column(("series" + std::to_string(s)).c_str(), kMaxThresholdMm + 1);
    for (int t = 0; t <= kMaxThresholdMm; ++t)
      share->SetValue(t, static_cast<float>(100 * series_[s].evaluation.successRate(t)));
    curves->AddColumn(share);
  }
  for (size_t s = 0; s < series_.size(); ++s) {
    vtkPlot* plot = success_->AddPlot(vtkChart::LINE);
    plot->SetInputData(curves, "threshold", ("series" + std::to_string(s)).c_str());
    const QColor c = series_[s].colour;
    plot->SetColor(static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                   static_cast<unsigned char>(c.blue()), 255);
    plot->SetWidth(2.5f);
    plot->SetLabel(series_[s].name.toStdString());
    plot->SetTooltipLabelFormat(tr("%l\n%y % of frames within %x mm").toStdString());
    plot->SetTooltipNotation(vtkAxis::FIXED_NOTATION);
    plot->SetTooltipPrecision(0);
  }
  success_->GetAxis(vtkAxis::BOTTOM)->SetRange(0, kMaxThresholdMm);
  success_->GetAxis(vtkAxis::LEFT)->SetRange(0, 100);
  joints_->Update();
  success_->Update();
  jointView_->update();
  successView_->update();
}

}  // namespace hv::widgets
