// The studio scene's speed on the demo: a frame step whose analysis is cached, redrawn, and the scene
// rotating, both at 1280x800. A GUI benchmark: run it under xvfb-run (software GL on the CI machine).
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
#include <memory>

namespace {

using hv::widgets::SceneView;
using hv::widgets::StudioDocument;

// The demo open on the default model in a shown 1280x800 scene, its first `frames` frames analysed.
struct Demo {
  StudioDocument document;
  SceneView scene{&document};
  explicit Demo(int frames) {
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
};

std::unique_ptr<Demo> theDemo;  // made on first use, gone before the QApplication
Demo& demo() {
  if (!theDemo) theDemo = std::make_unique<Demo>(2);
  return *theDemo;
}

// A frame step with its analysis cached: the cloud, the rig, the labels and the skeletons rebuilt, and a
// frame rendered.
void BM_FrameStepCached(benchmark::State& state) {
  Demo& d = demo();
  int frame = 0;
  for (auto _ : state) {
    frame = 1 - frame;
    d.document.showFrame(frame);
    QCoreApplication::processEvents();
    benchmark::DoNotOptimize(d.scene.grabImage());
  }
  state.counters["points"] = d.scene.pointCount();
  state.SetLabel("1280x800");
}
BENCHMARK(BM_FrameStepCached)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// Turning the analysed demo scene as a drag does: one camera step and one rendered frame per iteration.
void BM_RotateScene(benchmark::State& state) {
  Demo& d = demo();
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

// The floor under both: the same frame rendered again, nothing changed (the GL work and the read-back).
void BM_RenderOnly(benchmark::State& state) {
  Demo& d = demo();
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
