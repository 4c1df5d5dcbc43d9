// TimelineWidget on a real document: the error strip from Analyse All, a click or a drag going to the
// frame drawn under the mouse, Next Worst's walk down the errors, and the magenta marks of the annotations.
#include "WidgetTestData.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <cmath>

using hv::widgets::StudioDocument;
using hv::widgets::TimelineWidget;
namespace t = hv::widgets::test;

class TimelineWidgetTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  static constexpr int kFrames = 6;
  const QColor kMagenta{255, 80, 220}, kUnknown{70, 70, 74};

  struct Fixture {
    StudioDocument document;
    TimelineWidget timeline{&document};
  };
  // A 600x40 timeline (100 pixels a frame) of a 6-frame recording; with `sweep`, every frame analysed.
  bool setUp(Fixture& f, bool sweep, const QString& name = "timeline") {
    f.timeline.resize(600, 40);
    f.timeline.show();
    if (!QTest::qWaitForWindowExposed(&f.timeline)) return false;
    // Each test starts with nothing analysed: no analysis cache left beside the recording by an earlier one.
    for (const QString& cache : QDir(dir_.path()).entryList({name + ".analysis-*.h5"}))
      QFile::remove(dir_.filePath(cache));
    if (!t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, name, kFrames))) return false;
    hv::SelectionOptions options;
    options.selector = hv::Selector::Teacher;
    f.document.setSelectionOptions(options);
    if (!sweep) return true;
    QSignalSpy finished(f.document.sweep(), &hv::widgets::RecordingSweep::finished);
    f.document.analyseAllFrames();
    return finished.wait(60000) && f.document.sweep()->done() == kFrames;
  }
  // The colour drawn for frame `i`, a quarter into its column (clear of the current frame's line).
  static QColor columnColour(const QImage& image, int i, int count) {
    const double w = image.width() / double(count);
    return image.pixelColor(int(i * w + w / 4), image.height() / 2);
  }
  static void press(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
    QMouseEvent e(type, QPointF(at), w->mapToGlobal(QPointF(at)),
                  type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // Before the sweep every column is the unknown grey; after it each frame's column is coloured by its
  // error: a larger error is never greener (a smaller hue) than a smaller one, and the worst is red.
  void errorStripColoursEveryFrameByItsError() {
    Fixture f;
    QVERIFY(setUp(f, false));
    {
      const QImage before = f.timeline.grab().toImage();
      for (int i = 0; i < kFrames; ++i) QVERIFY(t::near(columnColour(before, i, kFrames), kUnknown, 2));
    }
    QSignalSpy finished(f.document.sweep(), &hv::widgets::RecordingSweep::finished);
    f.document.analyseAllFrames();
    QVERIFY(finished.wait(60000));
    const std::vector<double> errors = f.document.sweep()->frameErrors(f.document.selectionOptions());
    QCOMPARE(int(errors.size()), kFrames);
    const QImage image = f.timeline.grab().toImage();
    std::vector<float> hue(kFrames);
    for (int i = 0; i < kFrames; ++i) {
      QVERIFY(std::isfinite(errors[size_t(i)]));
      const QColor c = columnColour(image, i, kFrames);
      QVERIFY2(!t::near(c, kUnknown, 2), qPrintable(QString("frame %1 is still grey").arg(i)));
      hue[size_t(i)] = c.hsvHueF();
    }
    for (int a = 0; a < kFrames; ++a) {
      for (int b = 0; b < kFrames; ++b) {
        if (errors[size_t(a)] > errors[size_t(b)] + 1e-9) {
          QVERIFY2(hue[size_t(a)] <= hue[size_t(b)] + 0.01f,
                   qPrintable(QString("frame %1 (%2 mm) is greener than frame %3 (%4 mm)")
                                  .arg(a)
                                  .arg(errors[size_t(a)])
                                  .arg(b)
                                  .arg(errors[size_t(b)])));
        }
      }
    }
    const int worst = int(std::max_element(errors.begin(), errors.end()) - errors.begin());
    QVERIFY2(hue[size_t(worst)] < 0.02f, "the worst frame is not red");
  }

  // A click goes to the frame under the mouse and the white current-frame line moves there; a drag follows.
  void clickAndDragGoToTheFrameUnderTheMouse() {
    Fixture f;
    QVERIFY(setUp(f, false));
    QTest::mouseClick(&f.timeline, Qt::LeftButton, {}, QPoint(4 * 100 + 20, 20));
    QCOMPARE(f.document.frameIndex(), 4);
    const QImage image = f.timeline.grab().toImage();
    QVERIFY2(t::countColour(image, Qt::white, QRect(4 * 100 + 48, 0, 4, 40)) > 40, "no white line at frame 4");
    QCOMPARE(t::countColour(image, Qt::white, QRect(0 * 100 + 48, 0, 4, 40)), 0);
    press(&f.timeline, QEvent::MouseButtonPress, {2 * 100 + 10, 20}, Qt::LeftButton);
    QCOMPARE(f.document.frameIndex(), 2);
    press(&f.timeline, QEvent::MouseMove, {3 * 100 + 10, 20}, Qt::LeftButton);
    QCOMPARE(f.document.frameIndex(), 3);
    press(&f.timeline, QEvent::MouseButtonRelease, {3 * 100 + 10, 20}, Qt::NoButton);
    press(&f.timeline, QEvent::MouseMove, {5 * 100 + 10, 20}, Qt::NoButton);  // hovering moves nothing
    QCOMPARE(f.document.frameIndex(), 3);
  }

  // On a timeline narrower than the recording has frames, a click must still go to the frame drawn under
  // the mouse (columns are width/count wide).
  void clickOnANarrowTimelineGoesToTheFrameDrawnThere() {
    Fixture f;
    QVERIFY(setUp(f, false));
    f.timeline.resize(3, 40);  // half a pixel a frame
    QTRY_COMPARE(f.timeline.width(), 3);
    QTest::mouseClick(&f.timeline, Qt::LeftButton, {}, QPoint(2, 20));
    // Frame i is drawn from x = i * 0.5: x = 2 is frame 4 or 5.
    QVERIFY2(f.document.frameIndex() >= 4, qPrintable(QString("went to frame %1").arg(f.document.frameIndex())));
  }

  // Next Worst from anywhere goes to the largest error, then called from where it led walks down the
  // errors in descending order and wraps; other errors (another N) start the walk afresh.
  void nextWorstWalksDownTheErrors() {
    Fixture f;
    QVERIFY(setUp(f, false));
    QCOMPARE(f.timeline.nextWorst(0), -1);  // no errors before the sweep
    QSignalSpy finished(f.document.sweep(), &hv::widgets::RecordingSweep::finished);
    f.document.analyseAllFrames();
    QVERIFY(finished.wait(60000));
    const std::vector<double> errors = f.document.sweep()->frameErrors(f.document.selectionOptions());
    std::vector<double> sorted = errors;
    std::sort(sorted.rbegin(), sorted.rend());
    int at = f.timeline.nextWorst(3);
    QCOMPARE(errors[size_t(at)], sorted[0]);
    for (int k = 1; k < kFrames; ++k) {
      const int next = f.timeline.nextWorst(at);
      QVERIFY(next != at);
      QCOMPARE(errors[size_t(next)], sorted[size_t(k)]);
      at = next;
    }
    at = f.timeline.nextWorst(at);
    QCOMPARE(errors[size_t(at)], sorted[0]);  // wraps
    // A picked view or compare mode leave the errors as they are: the walk goes on.
    f.document.setPickedView(3);
    f.document.setCompareMode(true);
    at = f.timeline.nextWorst(at);
    QCOMPARE(errors[size_t(at)], sorted[1]);
    // Another N gives other errors: from where the old walk led, the new walk starts at the new worst.
    hv::SelectionOptions nine = f.document.selectionOptions();
    nine.views = 9;
    f.document.setSelectionOptions(nine);
    const std::vector<double> errorsNine = f.document.sweep()->frameErrors(nine);
    QVERIFY(errorsNine != errors);
    QCOMPARE(errorsNine[size_t(f.timeline.nextWorst(at))], *std::max_element(errorsNine.begin(), errorsNine.end()));
  }

  // Frames whose annotation matches the filter get a magenta tick on top; nextMarked visits them in order
  // and wraps; undoing an annotation removes its tick.
  void marksFollowTheFilterAndTheAnnotations() {
    Fixture f;
    QVERIFY(setUp(f, false, "timeline-marks"));
    hv::widgets::AnnotationDocument* annotations = f.document.annotations();
    auto edit = [&](int frame, auto change) {
      hv::FrameAnnotation a = annotations->frame(frame);
      change(a);
      annotations->change(frame, a, "test");
    };
    edit(3, [](hv::FrameAnnotation& a) { a.flagged = true; });
    edit(4, [](hv::FrameAnnotation& a) { a.flagged = true; });
    edit(5, [](hv::FrameAnnotation& a) { a.tags.insert("occlusion"); });
    auto ticks = [&] {
      const QImage image = f.timeline.grab().toImage();
      std::vector<int> marked;
      for (int i = 0; i < kFrames; ++i) {
        if (t::near(image.pixelColor(i * 100 + 50, 1), kMagenta, 0)) marked.push_back(i);
      }
      return marked;
    };
    QCOMPARE(ticks(), std::vector<int>{});  // "all": every frame is shown anyway, none marked
    QCOMPARE(f.timeline.nextMarked(0), -1);
    f.timeline.setMarkFilter("flagged");
    QCOMPARE(ticks(), (std::vector<int>{3, 4}));
    QCOMPARE(f.timeline.nextMarked(0), 3);
    QCOMPARE(f.timeline.nextMarked(3), 4);
    QCOMPARE(f.timeline.nextMarked(4), 3);
    f.timeline.setMarkFilter("tag:occlusion");
    QCOMPARE(ticks(), std::vector<int>{5});
    QCOMPARE(f.timeline.nextMarked(5), 5);  // the only one, after wrapping
    f.timeline.setMarkFilter("annotated");
    QCOMPARE(ticks(), (std::vector<int>{3, 4, 5}));
    annotations->undoStack()->undo();  // the tag on frame 5
    QCOMPARE(ticks(), (std::vector<int>{3, 4}));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  TimelineWidgetTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "TimelineWidgetTest.moc"
