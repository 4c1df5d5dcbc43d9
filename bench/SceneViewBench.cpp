// The studio scene's speed on the demo: a frame step whose analysis is cached, redrawn, and the scene
// rotating, both at 1280x800. A GUI benchmark: run it under xvfb-run (software GL on the CI machine).
// Each is measured twice: rendered and read back (grabImage, as exports do), and painted by the event
// loop onto the window, as the studio shows it (until the widget's frameSwapped).
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <ctime>
#include <memory>

namespace {

using hv::widgets::SceneView;
using hv::widgets::StudioDocument;

// The demo open on the default model in a shown 1280x800 scene, its first `frames` frames analysed.
struct Demo {
  StudioDocument document;
  SceneView scene{&document};
  int swapped = 0;  // frames that reached the window
  explicit Demo(int frames) {
    QObject::connect(&scene, &QOpenGLWidget::frameSwapped, [this] { ++swapped; });
    scene.setCameraAnimationMs(0);
    scene.resize(1280, 800);
    scene.show();
    if (!QTest::qWaitForWindowExposed(&scene)) qFatal("the scene was never shown");
    document.loadDefaultModel();
    document.open(QString(HV_SOURCE_DIR) + "/resources/demo");
    for (int i = frames - 1; i >= 0; --i) {
      document.showFrame(i);
      QElapsedTimer waited;
      waited.start();
      while (!document.analysis(i) && waited.elapsed() < 300000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    }
    scene.grabImage();
  }
  // Until the scene's next frame is on the window: the paint the event loop makes of an update().
  void waitForFrame() {
    const int seen = swapped;
    scene.update();
    QElapsedTimer waited;
    waited.start();
    while (swapped == seen && waited.elapsed() < 10000) QCoreApplication::processEvents();
  }
};

// The CPU time of the whole process, every thread (software OpenGL renders on threads of its own): on a
// machine that others share, it is what a change saves, whatever the wall clock says.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}
struct CpuCounter {
  benchmark::State& state;
  double start = processCpuMs();
  ~CpuCounter() {
    state.counters["cpu_ms"] =
        (processCpuMs() - start) / double(std::max<benchmark::IterationCount>(1, state.iterations()));
  }
};

std::unique_ptr<Demo> theDemo;  // made on first use, gone before the QApplication
Demo& demo() {
  if (!theDemo) theDemo = std::make_unique<Demo>(2);
  return *theDemo;
}

// A frame step with its analysis cached: the frame read, the cloud, the rig, the labels and the
// skeletons updated (the document's signals arrive at once), and one frame rendered and read back.
void BM_FrameStepCached(benchmark::State& state) {
  Demo& d = demo();
  CpuCounter cpu{state};
  int frame = 0;
  for (auto _ : state) {
    frame = 1 - frame;
    d.document.showFrame(frame);
    benchmark::DoNotOptimize(d.scene.grabImage());
  }
  state.counters["points"] = d.scene.pointCount();
  state.SetLabel("1280x800");
}
BENCHMARK(BM_FrameStepCached)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// The same step as the studio shows it: the event loop paints the scene onto the window.
void BM_FrameStepShown(benchmark::State& state) {
  Demo& d = demo();
  CpuCounter cpu{state};
  int frame = 0;
  for (auto _ : state) {
    frame = 1 - frame;
    d.document.showFrame(frame);
    d.waitForFrame();
  }
  state.SetLabel("1280x800, on the window");
}
BENCHMARK(BM_FrameStepShown)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// Turning the analysed demo scene as a drag does: one camera step and one rendered frame per iteration.
void BM_RotateScene(benchmark::State& state) {
  Demo& d = demo();
  CpuCounter cpu{state};
  d.scene.resetCamera();
  for (auto _ : state) {
    d.scene.renderer()->GetActiveCamera()->Azimuth(2);
    d.scene.renderer()->ResetCameraClippingRange();
    benchmark::DoNotOptimize(d.scene.grabImage());
  }
  state.SetItemsProcessed(state.iterations());  // items/s: frames per second
  state.SetLabel("1280x800, frames/s = items_per_second");
}
BENCHMARK(BM_RotateScene)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// Turning the scene as the studio shows it: each camera step painted onto the window.
void BM_RotateShown(benchmark::State& state) {
  Demo& d = demo();
  CpuCounter cpu{state};
  d.scene.resetCamera();
  for (auto _ : state) {
    d.scene.renderer()->GetActiveCamera()->Azimuth(2);
    d.scene.renderer()->ResetCameraClippingRange();
    d.waitForFrame();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("1280x800, on the window, frames/s = items_per_second");
}
BENCHMARK(BM_RotateShown)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// The floor under both: the same frame rendered again, nothing changed (the GL work and the read-back).
void BM_RenderOnly(benchmark::State& state) {
  Demo& d = demo();
  CpuCounter cpu{state};
  for (auto _ : state) {
    d.scene.renderWindow()->Modified();
    benchmark::DoNotOptimize(d.scene.grabImage());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("1280x800");
}
BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

}  // namespace

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QTemporaryDir settings;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  theDemo.reset();
  return 0;
}
