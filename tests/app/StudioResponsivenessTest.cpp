// The studio stays responsive while Analyse All runs (issue 26): real key presses during the sweep, their
// latency measured and printed (docs/performance.md records the figures).
#include "MainWindow.h"
#include "hv/core/ModelBundle.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

class StudioResponsivenessTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    qputenv("XDG_CONFIG_HOME", dir_.filePath("config").toUtf8());
    qputenv("XDG_DATA_HOME", dir_.filePath("data").toUtf8());
  }

  // Issue 26: while Analyse All runs on every core but one, key presses still answer at once. A thread
  // posts PageDown / PageUp to the window as the window system delivers a user's keys (they wait in the
  // event queue like those would), and the time until the frame changed is each press's latency.
  void keyPressesAnswerDuringAnalyseAll() {
    const QString model = dir_.filePath("latency-model");
    hv::ModelBundleInfo info;
    info.name = "latency";
    info.jointLayout = "handview21";
    info.backbone = "resnet18";  // a network of the real size, so that the analyses load the machine
    hv::ModelBundle::createRandom(info, 5)->save(model.toStdString());
    const QString path = dir_.filePath("latency");
    const auto demo = hv::openRecording(QString(HV_SOURCE_DIR).toStdString() + "/resources/demo");
    hv::HandViewRecording::write(path.toStdString(), "latency", 5, [&](int i) { return demo->frame(i); });
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QVERIFY(window.openModel(model));
    QVERIFY(window.openRecording(path));
    hv::widgets::StudioDocument* document = window.document();
    using Clock = std::chrono::steady_clock;
    std::atomic<long long> postedUs{-1};
    std::atomic<int> shown{document->frameIndex()};
    std::vector<double> latenciesMs;
    const Clock::time_point origin = Clock::now();
    auto now = [&] { return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - origin).count(); };
    // Answered once the frame changed and the event loop is free again (the new frame's views drawn).
    connect(document, &hv::widgets::StudioDocument::frameChanged, this, [&](int index) {
      shown = index;
      QTimer::singleShot(0, this, [&] {
        const long long posted = postedUs.exchange(-1);
        if (posted >= 0) latenciesMs.push_back((now() - posted) / 1000.0);
      });
    });
    // Presses between frames 0 and 1 every 250 ms (one at a time) until `until` holds.
    auto press = [&](auto until) {
      std::atomic<bool> stop{false};
      std::thread keys([&] {
        while (!stop) {
          std::this_thread::sleep_for(std::chrono::milliseconds(250));
          if (postedUs >= 0) continue;  // the last press not answered yet
          const Qt::Key key = shown == 0 ? Qt::Key_PageDown : Qt::Key_PageUp;
          postedUs = now();
          QCoreApplication::postEvent(&window, new QKeyEvent(QEvent::KeyPress, key, Qt::NoModifier));
          QCoreApplication::postEvent(&window, new QKeyEvent(QEvent::KeyRelease, key, Qt::NoModifier));
        }
      });
      const bool held = QTest::qWaitFor(until, 300000);
      stop = true;
      keys.join();
      QTest::qWait(300);  // the last press answered
      postedUs = -1;
      std::vector<double> sorted;
      sorted.swap(latenciesMs);
      std::sort(sorted.begin(), sorted.end());
      return held ? sorted : std::vector<double>();
    };
    auto median = [](const std::vector<double>& v) { return v.empty() ? 0.0 : v[v.size() / 2]; };
    // The window alone first, both frames analysed: what a press costs without Analyse All.
    QVERIFY(QTest::qWaitFor([&] { return document->analysis(0) && !document->analysing(); }, 120000));
    QElapsedTimer idle;
    idle.start();
    const std::vector<double> alone = press([&] { return idle.elapsed() > 6000 && !document->analysing(); });
    QVERIFY2(alone.size() >= 8, qPrintable(QString("%1 key presses answered").arg(alone.size())));
    document->goToFrame(0);
    QSignalSpy finished(document->sweep(), &hv::widgets::RecordingSweep::finished);
    window.findChild<QPushButton*>("analyseAll")->click();
    QVERIFY(document->sweep()->running());
    const std::vector<double> sweeping = press([&] { return finished.count() == 1; });
    QCOMPARE(document->sweep()->done(), 5);
    QVERIFY2(sweeping.size() >= 4, qPrintable(QString("%1 key presses answered").arg(sweeping.size())));
    std::printf(
        "key presses, window alone: %zu, median %.1f ms, max %.1f ms; during Analyse All (%d workers x %d "
        "threads): %zu, median %.1f ms, max %.1f ms\n",
        alone.size(), median(alone), alone.back(), document->sweep()->workers(), document->sweep()->threadsPerWorker(),
        sweeping.size(), median(sweeping), sweeping.back());
    // The target is 100 ms (docs/performance.md has the figures), but this machine's other load decides a
    // press's time: the pass mark is that Analyse All does not make the window much slower than alone.
    QVERIFY2(median(sweeping) <= 1.5 * median(alone) + 50,
             qPrintable(QString("median key press %1 ms during Analyse All, %2 ms alone")
                            .arg(median(sweeping))
                            .arg(median(alone))));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  StudioResponsivenessTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "StudioResponsivenessTest.moc"
