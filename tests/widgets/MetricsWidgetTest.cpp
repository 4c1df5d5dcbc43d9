// MetricsWidget on a real document: VTK charts of the sweep's hv::Evaluation under the selection options
// (a bar per joint with the model's joint names, success curves 0-80 mm in per cent) with the imported
// comparisons as further series, axes with ticks and units, and values on hover.
#include "WidgetTestData.h"
#include "hv/core/Evaluation.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/MetricsWidget.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDataArray.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkTooltipItem.h>
#include <QApplication>
#include <QFontInfo>
#include <QLabel>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTest>
#include <QTranslator>

using hv::widgets::MetricsWidget;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

namespace {
// The studio in Chinese, as far as the joint chart's axis title goes: it reads `title`.
class AxisTitleTranslator : public QTranslator {
 public:
  explicit AxisTitleTranslator(QString title) : title_(std::move(title)) {}
  bool isEmpty() const override { return false; }
  QString translate(const char* context, const char* source, const char*, int) const override {
    return QByteArray(context) == "hv::widgets::MetricsWidget" && QByteArray(source) == "mean error (mm)" ? title_
                                                                                                          : QString();
  }

 private:
  QString title_;
};
}  // namespace

class MetricsWidgetTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  static constexpr int kFrames = 5;

  struct Fixture {
    StudioDocument document;
    MetricsWidget metrics{&document};
  };
  bool setUp(Fixture& f, bool sweep, QSize size = {360, 420}) {
    f.metrics.resize(size);
    f.metrics.show();
    if (!QTest::qWaitForWindowExposed(&f.metrics)) return false;
    if (!t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, "metrics", kFrames))) return false;
    hv::SelectionOptions options;
    options.selector = hv::Selector::Teacher;
    f.document.setSelectionOptions(options);
    if (!sweep) return true;
    QSignalSpy finished(f.document.sweep(), &hv::widgets::RecordingSweep::finished);
    f.document.analyseAllFrames();
    return finished.wait(60000);
  }
  // Where `value` on `axis` is in the scene (VTK pixels, y up).
  static double along(vtkAxis* axis, double value, bool vertical) {
    const float* a = axis->GetPoint1();
    const float* b = axis->GetPoint2();
    const double f = (value - axis->GetMinimum()) / (axis->GetMaximum() - axis->GetMinimum());
    return vertical ? a[1] + f * (b[1] - a[1]) : a[0] + f * (b[0] - a[0]);
  }
  // The widget point of scene point (x, y) of `view`.
  static QPoint widgetPoint(hv::VtkViewWidget* view, double x, double y) {
    const double ratio = view->devicePixelRatioF();
    return QPoint(int(x / ratio), int((view->height() * ratio - 1 - y) / ratio));
  }
  static QStringList tickLabels(vtkAxis* axis) {
    QStringList out;
    vtkStringArray* labels = axis->GetTickLabels();
    for (vtkIdType i = 0; labels && i < labels->GetNumberOfValues(); ++i)
      out << QString::fromStdString(labels->GetValue(i));
    return out;
  }
  static void addBoundingComparisons(StudioDocument& document) {
    std::vector<Eigen::MatrixX3d> truth, off;
    for (int i = 0; i < kFrames; ++i) {
      truth.push_back(*document.recording()->frame(i).groundTruthXyzMm);
      off.push_back(truth.back().array() + 20.0);
    }
    document.addComparison(hv::Evaluation::evaluate("perfect", truth, truth));
    document.addComparison(hv::Evaluation::evaluate("20 mm off", truth, off));
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // Before the sweep only the hint shows: no charts, no series.
  void nothingIsPlottedBeforeTheSweep() {
    Fixture f;
    QVERIFY(setUp(f, false));
    QVERIFY(f.metrics.series().empty());
    QCOMPARE(f.metrics.jointChart()->GetNumberOfPlots(), 0);
    QCOMPARE(f.metrics.successChart()->GetNumberOfPlots(), 0);
    QVERIFY(!f.metrics.tabs()->isVisible());
  }

  // The current frame, analysed as it opens, is counted in good English: "over 1 frame", not "1 frames".
  void oneFrameIsOneFrame() {
    Fixture f;
    QVERIFY(setUp(f, false));
    auto* title = f.metrics.findChild<QLabel*>("metricsTitle");
    QTRY_VERIFY_WITH_TIMEOUT(!f.metrics.series().empty(), 60000);
    QVERIFY2(title->text().contains("over 1 frame:"), qPrintable(title->text()));
  }

  // One bar per joint, the model's joint names on the axis beside them, each as long as the evaluation's
  // mean error of its joint (read in the pixels along its row, or up its column); another N re-evaluates
  // and the bars follow. Rows where they are tall enough for the names, columns in a wide, low chart.
  void barsPerJointWithTheirNames() {
    Fixture f;
    QVERIFY(setUp(f, true));
    const hv::JointLayout& layout = hv::JointLayout::handView21();
    hv::VtkViewWidget* view = f.metrics.jointView();
    vtkChartXY* chart = f.metrics.jointChart();
    QStringList names;
    for (const std::string& name : layout.jointNames) names << QString::fromStdString(name);
    for (const QSize size : {QSize(360, 420), QSize(560, 300)}) {
      f.metrics.resize(size);
      QTRY_COMPARE(f.metrics.size(), size);
      for (int n : {3, 25}) {
        hv::SelectionOptions options = f.document.selectionOptions();
        options.views = n;
        f.document.setSelectionOptions(options);
        const std::vector<double> errors = f.document.sweep()->evaluation(options)->perJointErrorMm;
        QCOMPARE(chart->GetNumberOfPlots(), 1);
        const QImage image = view->grabImage();
        const bool columns = f.metrics.jointsInColumns();
        QCOMPARE(columns, size.height() < size.width());
        QCOMPARE(tickLabels(f.metrics.jointNameAxis()), names);  // room for every name
        vtkAxis* value = f.metrics.jointErrorAxis();
        vtkAxis* category = f.metrics.jointNameAxis();
        const double zero = along(value, 0, columns);
        int checked = 0;
        for (int j = 0; j < layout.jointCount(); ++j) {
          const double at = along(category, f.metrics.jointPosition(j), !columns);
          const double end = along(value, errors[size_t(j)], columns);
          const double mid = (zero + end) / 2;
          const QPoint inside = columns ? widgetPoint(view, at, mid) : widgetPoint(view, mid, at);
          const QPoint beyond = columns ? widgetPoint(view, at, end + 4) : widgetPoint(view, end + 4, at);
          const double ratio = view->devicePixelRatioF();
          const QColor in = image.pixelColor((QPointF(inside) * ratio).toPoint());
          const QColor out = image.pixelColor((QPointF(beyond) * ratio).toPoint());
          QVERIFY2(t::near(in, MetricsWidget::oursColour(), 8) && !t::near(out, MetricsWidget::oursColour(), 40),
                   qPrintable(QString("%1x%2, N=%3 joint %4 (%5 mm): %6 inside, %7 beyond the bar's end")
                                  .arg(size.width())
                                  .arg(size.height())
                                  .arg(n)
                                  .arg(j)
                                  .arg(errors[size_t(j)])
                                  .arg(in.name())
                                  .arg(out.name())));
          ++checked;
        }
        QCOMPARE(checked, 21);
      }
    }
  }

  // Both charts' axes carry tick labels and units; the success chart's runs 0-80 mm and 0-100 %, with
  // "100 %" inside the chart (not cut off at its top edge).
  void axesHaveTicksAndUnits() {
    Fixture f;
    QVERIFY(setUp(f, true));
    vtkChartXY* success = f.metrics.successChart();
    f.metrics.tabs()->setCurrentIndex(1);
    QVERIFY(QTest::qWaitForWindowExposed(f.metrics.successView()));
    f.metrics.successView()->grabImage();
    f.metrics.tabs()->setCurrentIndex(0);
    f.metrics.jointView()->grabImage();
    QVERIFY(QString::fromStdString(f.metrics.jointErrorAxis()->GetTitle()).contains("mm"));
    QVERIFY(f.metrics.jointNameAxis()->GetTitle().empty());  // the names say what they are
    QVERIFY2(tickLabels(f.metrics.jointErrorAxis()).size() >= 3,
             qPrintable(tickLabels(f.metrics.jointErrorAxis()).join(", ")));
    QVERIFY(QString::fromStdString(success->GetAxis(vtkAxis::BOTTOM)->GetTitle()).contains("mm"));
    QVERIFY(QString::fromStdString(success->GetAxis(vtkAxis::LEFT)->GetTitle()).contains("%"));
    QCOMPARE(tickLabels(success->GetAxis(vtkAxis::BOTTOM)), QStringList({"0", "20", "40", "60", "80"}));
    QCOMPARE(tickLabels(success->GetAxis(vtkAxis::LEFT)).last(), QString("100 %"));
    QCOMPARE(success->GetAxis(vtkAxis::LEFT)->GetMaximum(), 100.0);
    QCOMPARE(success->GetAxis(vtkAxis::BOTTOM)->GetMaximum(), 80.0);
    const double top = success->GetAxis(vtkAxis::LEFT)->GetPoint2()[1];
    const double height = f.metrics.successView()->height() * f.metrics.successView()->devicePixelRatioF();
    QVERIFY2(top + 12 < height, qPrintable(QString("the 100 % tick at %1 of %2 pixels").arg(top).arg(height)));
  }

  // Each imported comparison is one more series in both charts, with its name in the legend; opening
  // another recording drops them.
  void seriesFollowTheComparisons() {
    Fixture f;
    QVERIFY(setUp(f, true));
    QCOMPARE(f.metrics.jointChart()->GetNumberOfPlots(), 1);
    addBoundingComparisons(f.document);
    QCOMPARE(int(f.metrics.series().size()), 3);
    QVERIFY(f.metrics.successChart()->GetShowLegend());
    const QString title = f.metrics.findChild<QLabel*>("metricsTitle")->text();  // the bars' legend
    QVERIFY2(title.contains("perfect") && title.contains("20 mm off") && title.contains("TEACHER-3"),
             qPrintable(title));
    for (vtkChartXY* chart : {f.metrics.jointChart(), f.metrics.successChart()}) {
      QCOMPARE(chart->GetNumberOfPlots(), 3);
      QCOMPARE(QString::fromStdString(chart->GetPlot(1)->GetLabel()), QString("perfect"));
      QCOMPARE(QString::fromStdString(chart->GetPlot(2)->GetLabel()), QString("20 mm off"));
    }
    const QImage bars = f.metrics.jointView()->grabImage();
    QVERIFY(t::countColour(bars, MetricsWidget::comparisonColour(1), {}, 8) > 100);  // 20 mm for every joint
    f.document.open(t::synthRecording(dir_, "metrics-other", 2, 9));
    QCOMPARE(int(f.metrics.series().size()), 0);
    QCOMPARE(f.metrics.successChart()->GetNumberOfPlots(), 0);
  }

  // The charts' text (tick labels, axis titles, the legend, the tooltip) is the widget's type in the
  // charts' own pixels: presenter mode's larger font makes it larger and the plots give it room, and at
  // QT_SCALE_FACTOR=2 (--scale 2; run so again by CTest) it has twice the pixels.
  void textFollowsTheFont() {
    Fixture f;
    QVERIFY(setUp(f, true, {480, 560}));
    vtkChartXY* joints = f.metrics.jointChart();
    vtkChartXY* success = f.metrics.successChart();
    const double ratio = f.metrics.jointView()->devicePixelRatioF();
    auto expectSizes = [&](int px, const char* when) {
      QStringList wrong;
      auto check = [&](const char* what, int size) {
        if (size != px) wrong << QString("%1 %2").arg(what).arg(size);
      };
      for (vtkChartXY* chart : {joints, success}) {
        for (int a : {vtkAxis::LEFT, vtkAxis::BOTTOM}) {
          check("tick labels", chart->GetAxis(a)->GetLabelProperties()->GetFontSize());
          check("axis title", chart->GetAxis(a)->GetTitleProperties()->GetFontSize());
        }
        check("legend", chart->GetLegend()->GetLabelSize());
        check("legend text", chart->GetLegend()->GetLabelProperties()->GetFontSize());
        check("tooltip", chart->GetTooltip()->GetTextProperties()->GetFontSize());
      }
      return wrong.isEmpty() ? QString() : QString("%1, not %2 px: %3").arg(when).arg(px).arg(wrong.join(", "));
    };
    const int typePx = QFontInfo(f.metrics.font()).pixelSize();
    f.metrics.jointView()->grabImage();
    QString wrong = expectSizes(int(std::lround(typePx * ratio)), "the studio's type");
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    // Where the bars begin (right of the joints' names) and their axis runs (above its labels and title).
    QVERIFY(!f.metrics.jointsInColumns());
    const float left = joints->GetAxis(vtkAxis::BOTTOM)->GetPoint1()[0];
    const float bottom = joints->GetAxis(vtkAxis::BOTTOM)->GetPoint1()[1];
    QFont larger = f.metrics.font();
    larger.setPixelSize(2 * typePx);
    f.metrics.setFont(larger);
    f.metrics.jointView()->grabImage();
    wrong = expectSizes(int(std::lround(2 * typePx * ratio)), "twice the type");
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    QVERIFY(!f.metrics.jointsInColumns());
    const float* now = joints->GetAxis(vtkAxis::BOTTOM)->GetPoint1();
    QVERIFY2(
        now[0] > left + 20 * ratio && now[1] > bottom + 10 * ratio,
        qPrintable(QString("the bars' axis starts at %1,%2, was %3,%4").arg(now[0]).arg(now[1]).arg(left).arg(bottom)));
  }

  // The success chart's legend sits where no curve runs: a curve rises from the bottom left to the top
  // right, and a perfect one runs along the top from 0 mm, so the free corner is the bottom right.
  void successLegendLeavesTheCurvesInView() {
    Fixture f;
    QVERIFY(setUp(f, true));
    addBoundingComparisons(f.document);
    f.metrics.tabs()->setCurrentIndex(1);
    QVERIFY(QTest::qWaitForWindowExposed(f.metrics.successView()));
    const QImage image = f.metrics.successView()->grabImage();
    // The perfect curve along the 100 % line, from 0 mm to where the 20 mm-off curve joins it: every
    // column of it in view, none covered.
    vtkChartXY* chart = f.metrics.successChart();
    const int top = image.height() - 1 - int(std::lround(along(chart->GetAxis(vtkAxis::LEFT), 100, true)));
    const int from = int(along(chart->GetAxis(vtkAxis::BOTTOM), 1, false)),
              to = int(along(chart->GetAxis(vtkAxis::BOTTOM), 32, false));
    int hidden = 0;
    for (int x = from; x <= to; ++x) {
      bool seen = false;
      for (int y = top - 2; y <= top + 2 && !seen; ++y)
        seen = t::near(image.pixelColor(x, y), MetricsWidget::comparisonColour(0), 60);
      hidden += !seen;
    }
    QVERIFY2(hidden <= 2,
             qPrintable(QString("%1 of %2 columns of the perfect curve hidden").arg(hidden).arg(to - from + 1)));
  }

  // A second run (another model's `handview analyze --full` output) is drawn beside ours in both charts:
  // per-joint bars side by side, one success curve each, its name in the legend; closed, it goes.
  void secondRunIsDrawnBesideOurs() {
    Fixture f;
    QVERIFY(setUp(f, true));
    hv::ModelBundleInfo info;
    info.name = "metrics-second";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    const hv::Pipeline pipeline(hv::ModelBundle::createRandom(info, 11));
    hv::RecordingAnalyzerOptions options;
    options.fullAnalysis = true;
    hv::RecordingAnalyzer analyzer(pipeline, *f.document.recording(), options);
    hv::FrameResults results = analyzer.header();
    for (int i = 0; i < kFrames; ++i) results.frames.push_back(analyzer.analyze(i));
    const QString path = dir_.filePath("metrics-second-run.json");
    hv::FrameResults::writeJson(path.toStdString(), results);
    f.document.openSecondRun(path);
    QCOMPARE(int(f.metrics.series().size()), 2);
    const MetricsWidget::Series& second = f.metrics.series()[1];
    QCOMPARE(second.evaluation.frames, kFrames);
    QVERIFY(second.evaluation.meanErrorMm != f.metrics.series()[0].evaluation.meanErrorMm);
    for (vtkChartXY* chart : {f.metrics.jointChart(), f.metrics.successChart()}) {
      QCOMPARE(chart->GetNumberOfPlots(), 2);
      QCOMPARE(QString::fromStdString(chart->GetPlot(1)->GetLabel()), second.name);
    }
    const QString title = f.metrics.findChild<QLabel*>("metricsTitle")->text();
    QVERIFY2(title.contains(second.name), qPrintable(title));
    const QImage bars = f.metrics.jointView()->grabImage();
    QVERIFY(t::countColour(bars, MetricsWidget::oursColour(), {}, 8) > 50);
    QVERIFY(t::countColour(bars, second.colour, {}, 8) > 50);
    f.metrics.tabs()->setCurrentIndex(1);
    QVERIFY(QTest::qWaitForWindowExposed(f.metrics.successView()));
    const QImage curves = f.metrics.successView()->grabImage();
    QVERIFY(t::countColour(curves, MetricsWidget::oursColour(), {}, 20) > 50);
    QVERIFY(t::countColour(curves, second.colour, {}, 20) > 50);
    f.document.closeSecondRun();
    QCOMPARE(int(f.metrics.series().size()), 1);
    QCOMPARE(f.metrics.successChart()->GetNumberOfPlots(), 1);
  }

  // Hovering a bar shows its joint and value; hovering the success curve its share of frames and threshold.
  void hoverShowsTheValues() {
    Fixture f;
    QVERIFY(setUp(f, true));
    const hv::JointLayout& layout = hv::JointLayout::handView21();
    const std::vector<double> errors = f.metrics.series().front().evaluation.perJointErrorMm;
    hv::VtkViewWidget* view = f.metrics.jointView();
    vtkChartXY* chart = f.metrics.jointChart();
    view->grabImage();
    const int joint = 5;
    QVERIFY(!f.metrics.jointsInColumns());
    const double y = along(f.metrics.jointNameAxis(), f.metrics.jointPosition(joint), true);
    const double x = along(f.metrics.jointErrorAxis(), errors[joint] / 2, false);
    int frames = 0;
    QObject::connect(view, &QOpenGLWidget::frameSwapped, [&frames] { ++frames; });
    QTest::qWait(300);  // what was asked before
    frames = 0;
    QTest::mouseMove(view, widgetPoint(view, x, y));
    QTRY_VERIFY_WITH_TIMEOUT(!MetricsWidget::toolTipText(chart).isEmpty(), 30000);  // a slow machine, the sanitizers
    // ... and reaches the screen: the view repaints for it, unasked.
    QTRY_VERIFY2_WITH_TIMEOUT(frames > 0, "the tooltip was never drawn", 30000);
    const QString bar = MetricsWidget::toolTipText(chart);
    QVERIFY2(bar.contains(QString::fromStdString(layout.jointNames[joint])), qPrintable(bar));
    QVERIFY2(bar.contains(QString::number(errors[joint], 'f', 1) + " mm"), qPrintable(bar));

    // A comparison with three frames of five exact: 60 % at every threshold.
    std::vector<Eigen::MatrixX3d> truth, half;
    for (int i = 0; i < kFrames; ++i) {
      truth.push_back(*f.document.recording()->frame(i).groundTruthXyzMm);
      half.push_back(i < 3 ? truth.back() : Eigen::MatrixX3d(truth.back().array() + 200.0));
    }
    f.document.addComparison(hv::Evaluation::evaluate("three of five", truth, half));
    f.metrics.tabs()->setCurrentIndex(1);
    hv::VtkViewWidget* curveView = f.metrics.successView();
    QVERIFY(QTest::qWaitForWindowExposed(curveView));
    vtkChartXY* curve = f.metrics.successChart();
    curveView->grabImage();
    const QPoint on = widgetPoint(curveView, along(curve->GetAxis(vtkAxis::BOTTOM), 40, false),
                                  along(curve->GetAxis(vtkAxis::LEFT), 60, true));
    // (the scene's rows and the widget's may differ by the few pixels of the hit tolerance: the pointer
    // goes down over the curve)
    for (int dy = -12; dy <= 12 && MetricsWidget::toolTipText(curve).isEmpty(); dy += 2) {
      QTest::mouseMove(curveView, on + QPoint(0, dy));
      QTest::qWait(10);
    }
    QVERIFY(!MetricsWidget::toolTipText(curve).isEmpty());
    const QString point = MetricsWidget::toolTipText(curve);
    QVERIFY2(point.contains("three of five") && point.contains("60 % of frames within") && point.contains(" mm"),
             qPrintable(point));
  }

  // The success curves rise with the threshold and stay in 0-100 %, drawn in the chart; the perfect
  // comparison is at 100 % from 0 mm, the one 20 mm off reaches 100 % only at 20 mm.
  void successCurvesAreMonotoneInPercent() {
    Fixture f;
    QVERIFY(setUp(f, true));
    addBoundingComparisons(f.document);
    vtkChartXY* chart = f.metrics.successChart();
    QCOMPARE(chart->GetNumberOfPlots(), 3);
    for (vtkIdType p = 0; p < chart->GetNumberOfPlots(); ++p) {
      vtkTable* table = chart->GetPlot(p)->GetInput();
      vtkDataArray* x = vtkDataArray::SafeDownCast(table->GetColumnByName("threshold"));
      vtkDataArray* y = vtkDataArray::SafeDownCast(table->GetColumn(1 + p));
      QVERIFY(x && y);
      QCOMPARE(x->GetNumberOfTuples(), vtkIdType(MetricsWidget::kMaxThresholdMm + 1));
      QCOMPARE(x->GetTuple1(x->GetNumberOfTuples() - 1), 80.0);
      double previous = 0;
      for (vtkIdType i = 0; i < y->GetNumberOfTuples(); ++i) {
        const double v = y->GetTuple1(i);
        QVERIFY2(v >= 0 && v <= 100 && v >= previous - 1e-9,
                 qPrintable(QString("plot %1 at %2 mm: %3").arg(p).arg(i).arg(v)));
        previous = v;
      }
    }
    vtkTable* table = chart->GetPlot(1)->GetInput();
    QCOMPARE(table->GetColumn(2)->GetVariantValue(0).ToDouble(), 100.0);
    QCOMPARE(table->GetColumn(3)->GetVariantValue(19).ToDouble(), 0.0);
    QCOMPARE(table->GetColumn(3)->GetVariantValue(80).ToDouble(), 100.0);
    f.metrics.tabs()->setCurrentIndex(1);
    QVERIFY(QTest::qWaitForWindowExposed(f.metrics.successView()));
    const QImage image = f.metrics.successView()->grabImage();
    QVERIFY(t::countColour(image, MetricsWidget::oursColour(), {}, 20) > 50);
    QVERIFY(t::countColour(image, MetricsWidget::comparisonColour(0), {}, 20) > 50);
  }

  // A Chinese axis title is drawn with its glyphs: a title of strokes full of ink ("量") leaves far more
  // light pixels below the axis than one of single strokes ("一"); a font without the glyphs draws both
  // alike (nothing, or the same empty boxes).
  void chineseAxisTitlesAreDrawn() {
    auto inkBelowAxis = [this](const QString& title) -> int {
      AxisTitleTranslator translator(title);
      QCoreApplication::installTranslator(&translator);
      struct Uninstall {
        QTranslator* t;
        ~Uninstall() { QCoreApplication::removeTranslator(t); }
      } uninstall{&translator};
      Fixture f;
      if (!setUp(f, true)) return -1;
      if (f.metrics.jointsInColumns()) return -3;  // the title under the bars, as below
      if (QString::fromStdString(f.metrics.jointChart()->GetAxis(vtkAxis::BOTTOM)->GetTitle()) != title) return -2;
      hv::VtkViewWidget* view = f.metrics.jointView();
      const QImage image = view->grabImage();
      vtkAxis* axis = f.metrics.jointChart()->GetAxis(vtkAxis::BOTTOM);
      // Below the tick labels (a line under the axis), across the axis's length.
      const double ratio = view->devicePixelRatioF();
      const int top = image.height() - int(axis->GetPoint1()[1]) + int(18 * ratio);
      const QRect below(int(axis->GetPoint1()[0]), top, int(axis->GetPoint2()[0] - axis->GetPoint1()[0]),
                        image.height() - top);
      int ink = 0;
      for (int y = below.top(); y <= below.bottom(); ++y)
        for (int x = below.left(); x <= below.right(); ++x) ink += qGray(image.pixel(x, y)) > 110;
      return ink;
    };
    const int full = inkBelowAxis(QString::fromUtf8("\u91cf\u91cf\u91cf\u91cf (mm)"));
    const int thin = inkBelowAxis(QString::fromUtf8("\u4e00\u4e00\u4e00\u4e00 (mm)"));
    QVERIFY2(full > 0 && thin > 0, qPrintable(QString("%1, %2").arg(full).arg(thin)));
    QVERIFY2(full > 2 * thin, qPrintable(QString("light pixels under the axis: %1 for the full strokes, %2 for the "
                                                 "single ones")
                                             .arg(full)
                                             .arg(thin)));
  }

  // In the dock's sizes at 1024x640 (300x200) and 1280x800 (350x310) the bars keep a row or a column each,
  // long enough to read, and the joints' names never overlap; at 1280x800 every joint is named, upright
  // under its column, with the room its name needs between the axis and the chart's bottom edge.
  void readsInTheDocksSize() {
    Fixture f;
    QVERIFY(setUp(f, true, {300, 200}));
    const int typePx = QFontInfo(f.metrics.font()).pixelSize();
    for (const QSize size : {QSize(300, 200), QSize(350, 310)}) {
      f.metrics.resize(size);
      QTRY_COMPARE(f.metrics.size(), size);
      const QImage image = f.metrics.jointView()->grabImage();
      const bool columns = f.metrics.jointsInColumns();
      vtkAxis* category = f.metrics.jointNameAxis();
      const double slot = std::abs(along(category, 1, !columns) - along(category, 0, !columns));
      vtkAxis* value = f.metrics.jointErrorAxis();
      const double length = columns ? std::abs(value->GetPoint2()[1] - value->GetPoint1()[1])
                                    : std::abs(value->GetPoint2()[0] - value->GetPoint1()[0]);
      const double ratio = f.metrics.jointView()->devicePixelRatioF();
      // Names only where they do not overlap: every k-th when the rows (columns) are narrower than a line.
      const QStringList names = tickLabels(category);
      QVERIFY(names.size() >= 5 && names.first() == "wrist");
      const double labelGap = slot * (21.0 - 1) / std::max(1, int(names.size()) - 1);
      QVERIFY2(labelGap >= (typePx + 1) * ratio,
               qPrintable(QString("%1 names %2 pixels apart").arg(names.size()).arg(labelGap)));
      QVERIFY2(slot >= 4 * ratio && length > 100 * ratio,
               qPrintable(QString("%1x%2: %3 of %4 pixels, bars up to %5 pixels")
                              .arg(size.width())
                              .arg(size.height())
                              .arg(columns ? "columns" : "rows")
                              .arg(slot)
                              .arg(length)));
      if (size.width() != 350) continue;
      QCOMPARE(names.size(), 21);
      QVERIFY(columns);
      // The upright names: below the axis, from its line down to the longest name's length, is where
      // they are drawn; that room must be in the chart, and it has their ink.
      const QFontMetrics metrics(f.metrics.font());
      int longest = 0;
      for (const QString& name : names) longest = std::max(longest, metrics.horizontalAdvance(name));
      const double axisY = category->GetPoint1()[1];  // scene pixels from the bottom
      QVERIFY2(axisY >= (longest + 4) * ratio,
               qPrintable(QString("the names' axis is %1 pixels above the bottom; the longest name is %2 long")
                              .arg(axisY)
                              .arg(longest * ratio)));
      int ink = 0;
      const int top = image.height() - int(axisY) + int(6 * ratio);
      for (int y = top; y < image.height(); ++y)
        for (int x = int(category->GetPoint1()[0]); x < int(category->GetPoint2()[0]); ++x)
          ink += qGray(image.pixel(x, y)) > 150;
      QVERIFY2(ink > 21 * 20, qPrintable(QString("%1 light pixels under the columns").arg(ink)));
    }
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  MetricsWidgetTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "MetricsWidgetTest.moc"
