// StudioDocument's analyses on a real tiny model: every frame's analysis is kept for the whole recording,
// a kept frame is ready at once with views re-rendered exactly as the pipeline rendered them, and Analyse
// All keeps frames as they finish, cancels without losing them and resumes with the rest.
#include "WidgetTestData.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/FrameAnalysisQueue.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class StudioDocumentTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  static bool sweepFinishes(StudioDocument& document) {
    QSignalSpy finished(document.sweep(), &hv::widgets::RecordingSweep::finished);
    document.analyseAllFrames();
    return finished.wait(120000);
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // A frame shown long ago comes back at once, its views drawn again equal to the pipeline's.
  void keptFrameIsReadyAtOnceWithTheSameViews() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "kept", 8)));
    QVERIFY(t::waitForAnalysis(document, 0));
    const hv::FrameAnalysis first = *document.currentAnalysis();
    QCOMPARE(first.renderedViewsMm.size(), size_t(25 * 176 * 176));
    // More frames than the queue keeps pixels for: frame 0's rendered views are dropped meanwhile.
    for (int i = 1; i <= hv::widgets::FrameAnalysisQueue::kRenderedFrames + 1; ++i) {
      document.goToFrame(i);
      QVERIFY(t::waitForAnalysis(document, i));
    }
    QVERIFY(document.store().analysis(0) != nullptr);
    QVERIFY(document.store().analysis(0)->renderedViewsMm.empty());  // numbers only in the store
    QSignalSpy ready(&document, &StudioDocument::analysisReady);
    QElapsedTimer clock;
    clock.start();
    document.goToFrame(0);
    QCOMPARE(ready.count(), 1);  // at once: no worker ran
    QVERIFY(!document.analysing());
    std::printf("kept frame shown again in %lld ms\n", static_cast<long long>(clock.elapsed()));
    const hv::FrameAnalysis& again = *document.currentAnalysis();
    QVERIFY(again.renderedViewsMm == first.renderedViewsMm);
    QVERIFY(again.crop.depthMm == first.crop.depthMm);
    QCOMPARE(again.teacherLogits, first.teacherLogits);
    for (size_t v = 0; v < first.views.size(); ++v) {
      QVERIFY(again.views[v].xyzMm == first.views[v].xyzMm);
      QVERIFY(again.views[v].uvdCrop == first.views[v].uvdCrop);
    }
  }

  // Analyse All keeps each frame as it finishes: the errors appear before it ends, every frame is
  // kept afterwards, and the kept numbers are what RecordingAnalyzer gives for that frame.
  void analyseAllKeepsEveryFrameAsItFinishes() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "all", 8)));
    int partial = 0;
    connect(&document, &StudioDocument::sweepChanged, this, [&] {
      if (!document.sweep()->running()) return;
      int known = 0;
      for (double e : document.sweep()->frameErrors(document.selectionOptions())) known += std::isfinite(e);
      if (known > 0 && known < 8) ++partial;
    });
    QVERIFY(sweepFinishes(document));
    QCOMPARE(document.store().keptCount(), 8);
    QVERIFY2(partial > 0, "the errors showed only at the end");
    for (int i = 0; i < 8; ++i) QVERIFY(document.analysis(i) != nullptr);

    const hv::RecordingAnalyzerOptions options = document.analyzerOptions();
    hv::RecordingAnalyzer analyzer(*document.pipeline(), *document.recording(), options);
    hv::SelectionOptions teacher;
    teacher.selector = hv::Selector::Teacher;
    for (int i : {2, 5}) {
      const hv::AnalysedFrame fresh = analyzer.analyzeAndKeep(i);
      const hv::FrameResult a = fresh.result(teacher, true), b = document.store().get(i)->result(teacher, true);
      QCOMPARE(a.views, b.views);
      QVERIFY((a.xyzMm - b.xyzMm).cwiseAbs().maxCoeff() < 1e-3);
      QVERIFY(std::abs(*a.errorMm - *b.errorMm) < 1e-3);
    }
  }

  // Cancel keeps what finished; Analyse All again analyses only the rest.
  void cancelKeepsFinishedFramesAndResumeDoesTheRest() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "resume", 10)));
    QSignalSpy finished(document.sweep(), &hv::widgets::RecordingSweep::finished);
    document.analyseAllFrames();
    QVERIFY(QTest::qWaitFor([&] { return document.store().keptCount() >= 3; }, 120000));
    document.cancelAnalyseAll();
    QVERIFY(finished.wait(60000));
    const int kept = document.store().keptCount();
    QVERIFY2(kept < 10, "the sweep ended before it was cancelled");
    std::vector<const hv::AnalysedFrame*> before;
    for (int i = 0; i < 10; ++i) before.push_back(document.store().get(i));
    QVERIFY(sweepFinishes(document));
    QCOMPARE(document.store().keptCount(), 10);
    for (int i = 0; i < 10; ++i) {
      if (before[static_cast<size_t>(i)]) QCOMPARE(document.store().get(i), before[static_cast<size_t>(i)]);  // not redone
    }
    // A new model's numbers are another model's: nothing is kept across it.
    document.loadModel(t::tinyModel(dir_));
    QVERIFY(document.store().keptCount() <= 1);
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  StudioDocumentTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "StudioDocumentTest.moc"
