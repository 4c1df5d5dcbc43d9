// Metrics of the analysed recording under the current options, beside the results imported for
// comparison: the mean error of each joint (a bar each, the model's joint names on the axis) and the
// success curves (share of frames whose every joint is within a threshold, 0-80 mm, in per cent), drawn
// with VTK's Charts module in our VtkViewWidget, with axes, units, legends and values on hover.
#pragma once

#include "hv/core/Evaluation.h"

#include <vtkNew.h>
#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <vector>

class QLabel;
class QStackedWidget;
class QTabWidget;
class vtkAxis;
class vtkChartXY;
class vtkContextActor;
class vtkContextInteractorStyle;

namespace hv {
class VtkViewWidget;
}

namespace hv::widgets {

class StudioDocument;

class MetricsWidget : public QWidget {
  Q_OBJECT

 public:
  // One method's numbers as drawn: ours under the current options first, then each comparison.
  struct Series {
    QString name;
    QColor colour;
    MethodEvaluation evaluation;
  };
  // The document's sweep evaluated under its selection options, beside the results imported for comparison.
  explicit MetricsWidget(StudioDocument* document, QWidget* parent = nullptr);
  ~MetricsWidget() override;
  static QColor comparisonColour(int index);
  static QColor oursColour();
  // The thresholds of the success curves, in mm.
  static constexpr int kMaxThresholdMm = 80;

  const std::vector<Series>& series() const { return series_; }
  vtkChartXY* jointChart() const;
  vtkChartXY* successChart() const;
  // The joint chart's axes: its names run down the left (bars in rows) where the rows are tall enough for
  // them, else along the bottom, upright (bars in columns), where the columns are wide enough.
  vtkAxis* jointNameAxis() const;
  vtkAxis* jointErrorAxis() const;
  bool jointsInColumns() const { return columns_; }
  // Where `joint`'s bars are on jointNameAxis().
  double jointPosition(int joint) const;
  VtkViewWidget* jointView() const { return jointView_; }
  VtkViewWidget* successView() const { return successView_; }
  QTabWidget* tabs() const { return tabs_; }
  // The text the chart shows in its tooltip now (empty when it shows none).
  static QString toolTipText(vtkChartXY* chart);
  QSize sizeHint() const override { return {360, 380}; }
  // Short enough to share a 640-pixel screen's height with the selection dock, which must be seen whole.
  QSize minimumSizeHint() const override { return {240, 180}; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void refresh();
  void rebuild();
  // Bars in rows or columns (whichever names more joints), the names on their axis, both axes' ranges.
  void arrangeJoints();
  // The charts' fonts and axis titles; a font with Chinese glyphs where the titles or the series' names need one.
  void styleTexts();
  int typePx() const;       // the widget's type, in widget pixels
  int chartTextPx() const;  // the charts' text, in their render windows' pixels

  StudioDocument* document_;
  std::vector<Series> series_;
  std::vector<std::string> jointNames_;
  QLabel* title_;
  QStackedWidget* stack_;
  QLabel* empty_;
  QTabWidget* tabs_;
  VtkViewWidget* jointView_;
  VtkViewWidget* successView_;
  vtkNew<vtkContextActor> jointActor_, successActor_;
  vtkNew<vtkChartXY> joints_, success_;
  vtkNew<vtkContextInteractorStyle> jointStyle_, successStyle_;
  QString errorAxisTitle_;
  double worstJointErrorMm_ = 1;
  bool columns_ = false;
  bool cjk_ = false;
  int textPx_ = 0;  // the size the charts' text was last given (0: not yet)
};

}  // namespace hv::widgets
