// MetricsWidget on a real document: the per-joint bars and the success curve drawn from the sweep's
// hv::Evaluation under the selection options, and the curves of imported comparisons.
#include "WidgetTestData.h"
#include "hv/core/Evaluation.h"
#include "hv/core/JointLayout.h"
#include "hv/widgets/VtkViewWidget.h"
#include "hv/widgets/MetricsWidget.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"

#include <QApplication>
#include <QSignalSpy>
#include <QTest>

using hv::widgets::MetricsWidget;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class MetricsWidgetTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  static constexpr int kFrames = 5;
  const QColor kOurs{90, 200, 255};
  static inline const QColor kAxisGrey{120, 120, 120};

  struct Fixture {
    StudioDocument document;
    MetricsWidget metrics{&document};
  };
  bool setUp(Fixture& f, bool sweep) {
    f.metrics.resize(480, 420);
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
  static QColor finger(hv::Finger finger) {
    const auto c = hv::fingerColour(finger);
    return {c[0], c[1], c[2]};
  }
  struct Bar {
    int left, right, height;
    QColor colour;
  };
  // The bars of the upper plot, left to right: runs of columns holding a finger colour above the axis line
  // (the row of the upper half with the most axis-grey pixels).
  static std::vector<Bar> bars(const QImage& image) {
    int axis = 0, most = 0;
    for (int y = 0; y < image.height() / 2; ++y) {
      const int n =
          t::countColour(image, kAxisGrey, QRect(0, y, image.width(), 1), 50);  // antialiased: half on two rows
      if (n > most) most = n, axis = y;
    }
    if (most < image.width() * 7 / 10) return {};  // no axis across the plot: no plot (text rows have fewer)
    std::vector<QColor> fingers;
    for (hv::Finger f : {hv::Finger::Thumb, hv::Finger::Index, hv::Finger::Middle, hv::Finger::Ring, hv::Finger::Little,
                         hv::Finger::Palm})
      fingers.push_back(finger(f));
    std::vector<Bar> out;
    bool inBar = false;
    for (int x = 0; x < image.width(); ++x) {
      int height = 0;
      QColor colour;
      for (const QColor& c : fingers) {
        const int n = t::countColour(image, c, QRect(x, 22, 1, axis - 22));
        if (n > height) height = n, colour = c;
      }
      if (height == 0) {
        inBar = false;
        continue;
      }
      if (!inBar) out.push_back({x, x, 0, colour});
      inBar = true;
      out.back().right = x;
      out.back().height = std::max(out.back().height, height);
    }
    return out;
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // Before the sweep only the hint is drawn: no bars, no curve.
  void nothingIsPlottedBeforeTheSweep() {
    Fixture f;
    QVERIFY(setUp(f, false));
    const QImage image = f.metrics.grab().toImage();
    QVERIFY(bars(image).empty());
    QCOMPARE(t::countColour(image, kOurs), 0);
  }

  // One bar per joint in its finger's colour, their heights in the proportions of the evaluation's mean
  // per-joint errors; another N re-evaluates and the bars follow.
  void barsShowThePerJointErrors() {
    Fixture f;
    QVERIFY(setUp(f, true));
    const hv::JointLayout& layout = hv::JointLayout::handView21();
    for (int n : {3, 25}) {
      hv::SelectionOptions options = f.document.selectionOptions();
      options.views = n;
      f.document.setSelectionOptions(options);
      const std::optional<hv::MethodEvaluation> evaluation = f.document.sweep()->evaluation(options);
      QVERIFY(evaluation);
      QCOMPARE(evaluation->frames, kFrames);
      const std::vector<double>& errors = evaluation->perJointErrorMm;
      const std::vector<Bar> shown = bars(f.metrics.grab().toImage());
      QCOMPARE(int(shown.size()), layout.jointCount());
      const size_t top = size_t(std::max_element(errors.begin(), errors.end()) - errors.begin());
      QVERIFY(shown[top].height > 50);
      for (size_t j = 0; j < shown.size(); ++j) {
        QCOMPARE(shown[j].colour, finger(layout.jointFingers[j]));
        const double expected = shown[top].height * errors[j] / errors[top];
        QVERIFY2(std::abs(shown[j].height - expected) <= 2.5,
                 qPrintable(QString("N=%1 joint %2: bar %3 pixels, %4 expected from %5 mm")
                                .arg(n)
                                .arg(j)
                                .arg(shown[j].height)
                                .arg(expected)
                                .arg(errors[j])));
      }
    }
  }

  // The success curve rises with the threshold and lies between two imported comparisons that bound it:
  // a perfect method (every frame within 0 mm: the top edge) and one 200 mm off (no frame: the bottom edge).
  void successCurveLiesBetweenBoundingComparisons() {
    Fixture f;
    QVERIFY(setUp(f, false));
    std::vector<Eigen::MatrixX3d> truth, off;
    for (int i = 0; i < kFrames; ++i) {
      truth.push_back(*f.document.recording()->frame(i).groundTruthXyzMm);
      off.push_back(truth.back().array() + 200.0);
    }
    f.document.addComparison(hv::Evaluation::evaluate("perfect", truth, truth));
    f.document.addComparison(hv::Evaluation::evaluate("far off", truth, off));
    // The bounds' rows, seen before our curve can cover one of them: where most of each colour is in the
    // lower half.
    const QImage bounds = f.metrics.grab().toImage();
    QCOMPARE(t::countColour(bounds, kOurs), 0);
    auto rowOf = [&](const QColor& c) {
      int best = -1, most = 0;
      for (int y = bounds.height() / 2; y < bounds.height(); ++y) {
        const int n = t::countColour(bounds, c, QRect(0, y, bounds.width(), 1), 60);
        if (n > most) most = n, best = y;
      }
      return std::pair{best, most};
    };
    const auto [perfectRow, perfectPixels] = rowOf(MetricsWidget::comparisonColour(0));
    const auto [offRow, offPixels] = rowOf(MetricsWidget::comparisonColour(1));
    QVERIFY2(perfectPixels > 100 && offPixels > 100, "the comparisons' curves are not drawn");
    QVERIFY(perfectRow < offRow - 50);
    QSignalSpy finished(f.document.sweep(), &hv::widgets::RecordingSweep::finished);
    f.document.analyseAllFrames();
    QVERIFY(finished.wait(60000));
    QCOMPARE(int(f.document.comparisons().size()), 2);  // the sweep keeps them
    const QImage image = f.metrics.grab().toImage();
    // Our curve, column by column: its topmost pixel never falls towards larger thresholds. Its legend
    // ("HandView (current options)", in its colour) takes the rows just under the top edge: skipped.
    const int legendBottom = perfectRow + 21;
    int previous = image.height(), columns = 0;
    for (int x = 0; x < image.width(); ++x) {
      int top = -1;
      for (int y = legendBottom; y <= offRow + 2 && top < 0; ++y) {
        if (t::near(image.pixelColor(x, y), kOurs, 0)) top = y;
      }
      if (top < 0) continue;
      ++columns;
      QVERIFY2(top <= previous + 2, qPrintable(QString("the success curve falls at x = %1").arg(x)));
      previous = std::min(previous, top);
    }
    QVERIFY(columns > 100);
    // The curve ends at 80 mm: as high between the bounds as the share of frames within 80 mm.
    const double share = f.document.sweep()->evaluation(f.document.selectionOptions())->successRate(80);
    qInfo() << "share of frames within 80 mm:" << share << "curve ends at row" << previous << "between" << perfectRow
            << offRow;
    const double expectedRow = offRow - share * (offRow - perfectRow);
    QVERIFY2(
        std::abs(previous - expectedRow) <= 3,
        qPrintable(QString("curve ends at row %1, %2 expected (share %3)").arg(previous).arg(expectedRow).arg(share)));
  }

  // Comparisons alone (nothing analysed yet) are drawn at once, and opening another recording drops them.
  void comparisonsShowWithoutASweepAndGoWithTheRecording() {
    Fixture f;
    QVERIFY(setUp(f, false));
    std::vector<Eigen::MatrixX3d> truth{*f.document.groundTruth()};
    f.document.addComparison(hv::Evaluation::evaluate("perfect", truth, truth));
    QVERIFY(t::countColour(f.metrics.grab().toImage(), MetricsWidget::comparisonColour(0), {}, 60) > 100);
    f.document.open(t::synthRecording(dir_, "metrics-other", 2, 9));
    QCOMPARE(t::countColour(f.metrics.grab().toImage(), MetricsWidget::comparisonColour(0), {}, 60), 0);
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  MetricsWidgetTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "MetricsWidgetTest.moc"
