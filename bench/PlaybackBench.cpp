// Playback of kept frames in the whole studio window (issue 25: at least 20 frames/s at 1280x800 with
// everything drawn). A GUI benchmark: run it under xvfb-run (software GL on the CI machine).
// BM_PlayKeptFrames presses Play (Loop on) in a real MainWindow over a recording of the demo's first
// frames, all analysed, and counts the frames playback says it showed; BM_KeptFrameStep splits one frame's time into
// the document's step (its signals and the widgets' updates) and the window's paint.
#include "MainWindow.h"
#include "behaviors/PlaybackBehavior.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"
#include "hv/widgets/VtkViewWidget.h"

#include <benchmark/benchmark.h>
#include <QAbstractButton>
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>

namespace {

constexpr int kFrames = 12;  // the demo's first frames, each analysed before playback starts

// The demo's first kFrames frames as a recording of their own, so that looping plays only kept frames.
QString keptFramesRecording(const QTemporaryDir& dir) {
  const QString path = dir.filePath("demo-head");
  const auto demo = hv::openRecording(HV_SOURCE_DIR "/resources/demo");
  hv::HandViewRecording::write(path.toStdString(), "the demo's first frames", kFrames,
                               [&](int i) { return demo->frame(i); });
  return path;
}

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// The studio at 1280x800 on the demo, its first kFrames frames analysed and kept, Loop on.
struct Studio {
  QTemporaryDir dir;
  hv::studio::MainWindow window;
  hv::studio::PlaybackBehavior* playback = nullptr;
  QAbstractButton* play = nullptr;
  Studio() {
    window.setBatchMode(true);
    window.resize(1280, 800);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) qFatal("the window was never shown");
    if (!window.openRecording(keptFramesRecording(dir))) qFatal("the demo did not open");
    hv::widgets::StudioDocument* document = window.document();
    for (int i = kFrames - 1; i >= 0; --i) {
      document->goToFrame(i);
      QElapsedTimer waited;
      waited.start();
      while (!document->analysis(i) && waited.elapsed() < 300000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
      if (!document->analysis(i)) qFatal("frame %d was never analysed", i);
    }
    playback = window.findChild<hv::studio::PlaybackBehavior*>();
    play = window.findChild<QAbstractButton*>("play");
    if (!playback || !play) qFatal("no playback in the window");
    QTest::qWait(200);
  }
};

std::unique_ptr<Studio> theStudio;  // made on first use, gone before the QApplication
Studio& studio() {
  if (!theStudio) theStudio = std::make_unique<Studio>();
  return *theStudio;
}

// Play over the kept frames: each iteration is one frame playback says it showed (analysis drawn,
// the event loop's paint of it done before the next). items_per_second is the frame rate.
void BM_PlayKeptFrames(benchmark::State& state) {
  Studio& s = studio();
  hv::widgets::StudioDocument* document = s.window.document();
  int shown = 0;
  bool allKept = true;
  const auto connection = QObject::connect(s.playback, &hv::studio::PlaybackBehavior::frameShown, [&](int index) {
    ++shown;
    allKept = allKept && document->analysis(index) != nullptr;
  });
  const double cpuStart = processCpuMs();
  s.play->click();  // Loop is on: it plays the kept frames round and round
  for (auto _ : state) {
    const int seen = shown;
    while (shown == seen) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  }
  s.play->click();
  QTest::qWait(100);
  QObject::disconnect(connection);
  if (!allKept) state.SkipWithError("a frame not kept was shown");
  state.counters["cpu_ms"] =
      (processCpuMs() - cpuStart) / double(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("1280x800, frames/s = items_per_second");
}
BENCHMARK(BM_PlayKeptFrames)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5);

// One kept frame by hand: goToFrame (the document's signals, the widgets' work) and then the paint of
// everything it marked for update; counters split the wall time between the two.
void BM_KeptFrameStep(benchmark::State& state) {
  Studio& s = studio();
  hv::widgets::StudioDocument* document = s.window.document();
  double stepMs = 0;
  double paintMs = 0;
  int frame = 0;
  const double cpuStart = processCpuMs();
  for (auto _ : state) {
    frame = (frame + 1) % kFrames;
    QElapsedTimer t;
    t.start();
    document->goToFrame(frame);
    stepMs += double(t.nsecsElapsed()) * 1e-6;
    t.restart();
    QCoreApplication::processEvents();
    paintMs += double(t.nsecsElapsed()) * 1e-6;
  }
  const double n = double(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["step_ms"] = stepMs / n;
  state.counters["paint_ms"] = paintMs / n;
  state.counters["cpu_ms"] = (processCpuMs() - cpuStart) / n;
  state.SetLabel("1280x800");
}
BENCHMARK(BM_KeptFrameStep)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// The gallery's paint alone (25 views, their skeletons and labels) at its size in the window.
void BM_GalleryPaint(benchmark::State& state) {
  Studio& s = studio();
  auto* gallery = s.window.findChild<hv::widgets::ViewGallery*>();
  QImage image(gallery->size(), QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    gallery->render(&image);
    benchmark::DoNotOptimize(image.bits());
  }
  state.SetLabel(QString("%1x%2").arg(gallery->width()).arg(gallery->height()).toStdString());
}
BENCHMARK(BM_GalleryPaint)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

// With HV_BENCH_PAINTS set: the wall time of every widget's paint events and of the posted events by
// receiver class, printed at the end, to say which widget a frame's paint goes to.
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    if (!timed_) return QApplication::notify(receiver, event);
    QElapsedTimer t;
    t.start();
    const QEvent::Type type = event->type();
    const bool result = QApplication::notify(receiver, event);
    if (type == QEvent::Paint || type == QEvent::LayoutRequest || type == QEvent::UpdateRequest) {
      const QString key =
          QString("%1 %2 %3").arg(int(type)).arg(receiver->metaObject()->className(), receiver->objectName());
      auto& [ms, count] = times_[key];
      ms += double(t.nsecsElapsed()) * 1e-6;
      ++count;
    }
    return result;
  }
  void print() const {
    for (const auto& [key, v] : times_)
      if (v.first > 5) std::fprintf(stderr, "%10.1f ms %6d  %s\n", v.first, v.second, qPrintable(key));
  }
  bool timed_ = qEnvironmentVariableIsSet("HV_BENCH_PAINTS");
  std::map<QString, std::pair<double, int>> times_;
};

}  // namespace

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  TimedApplication app(argc, argv);
  QTemporaryDir settings;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
  QStandardPaths::setTestModeEnabled(true);  // the analysis cache and window state of a fresh user
  benchmark::Initialize(&argc, argv);
  studio();  // the analyses first, so that a profiler attached after this line sees playback alone
  app.times_.clear();
  std::fprintf(stderr, "hv_bench_playback: %d frames analysed, playing\n", kFrames);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  app.print();
  theStudio.reset();
  return 0;
}
