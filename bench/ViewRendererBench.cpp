// Rendering speed: 25 views of one frame on the CPU, and 64 frames x 25 views on CUDA.
#include "ViewBatchRenderer.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ViewRenderer.h"

#include <ATen/ATen.h>
#include <benchmark/benchmark.h>
#include <omp.h>
#include <cmath>

#ifdef HV_BENCH_CUDA_SYNC
#include <cuda_runtime.h>
#endif

namespace {

// A hand-like crop: a palm ellipse and five finger strokes at 450-530 mm (like the golden fixture).
hv::DepthFrame handLikeFrame() {
  hv::DepthFrame frame;
  frame.intrinsics = hv::CameraIntrinsics::preset(hv::Dataset::Nyu);
  frame.depthMm.assign(640 * 480, 0.0f);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const double du = (u - 320) / 60.0, dv = (v - 270) / 70.0;
      bool inside = du * du + dv * dv < 1;
      for (int f = 0; f < 5; ++f) {
        const double fu = 320 - 60 + 30 * f;
        inside |= std::abs(u - fu) < 9 && v > 120 && v < 220;
      }
      if (inside) frame.depthMm[v * 640 + u] = static_cast<float>(480 + 0.2 * (v - 200) + 0.1 * (u - 320));
    }
  }
  return frame;
}

struct Batch {
  at::Tensor crops, params;
};

Batch makeBatch(int frames) {
  const hv::DepthFrame frame = handLikeFrame();
  const hv::HandCrop crop = hv::HandCrop::fromFrame(frame, {320, 240, 490}, Eigen::Vector3d::Constant(280));
  std::vector<hv::ViewGeometry> geometries(frames,
                                           hv::ViewGeometry(crop, frame.intrinsics, hv::VirtualCameraRig::grid25()));
  Batch b;
  b.crops = at::from_blob(const_cast<float*>(crop.depthMm.data()), {1, 176, 176}, at::kFloat).repeat({frames, 1, 1});
  b.params = hv::ViewBatchRenderer::renderParams(geometries, hv::VirtualCameraRig::uniformSubset(25));
  return b;
}

void RenderCpu25Views(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const Batch b = makeBatch(1);
  for (auto _ : state) {
    at::Tensor out = hv::ViewBatchRenderer::render(b.crops, b.params);
    benchmark::DoNotOptimize(out.data_ptr());
  }
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(RenderCpu25Views)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void RenderCuda25Views(benchmark::State& state) {
  if (!hv::ViewRenderer::cudaAvailable() || !at::hasCUDA()) {
    state.SkipWithError("no CUDA renderer or GPU");
    return;
  }
  const int frames = static_cast<int>(state.range(0));
  Batch b = makeBatch(frames);
  b.crops = b.crops.cuda();
  b.params = b.params.cuda();
  at::Tensor out = hv::ViewBatchRenderer::render(b.crops, b.params);
  for (auto _ : state) {
    out = hv::ViewBatchRenderer::render(b.crops, b.params);
#ifdef HV_BENCH_CUDA_SYNC
    cudaDeviceSynchronize();
#else
    benchmark::DoNotOptimize(out.sum().item<int64_t>());  // forces completion on the GPU
#endif
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()) * frames, benchmark::Counter::kIsRate);
}
BENCHMARK(RenderCuda25Views)->Arg(64)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
