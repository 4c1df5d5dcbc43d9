// Network and whole-frame speed: A2J on 1 and 25 views, teacher, student, UNIFORM-25 and LIGHT-N frames.
// Backbone from HV_BENCH_BACKBONE (default resnet50), device from HV_BENCH_DEVICE (cpu or cuda).
#include "hv/core/HandCrop.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "nn/ModelNetworks.h"

#include <benchmark/benchmark.h>
#include <torch/cuda.h>
#include <torch/torch.h>
#include <cstdlib>

namespace {

hv::Device benchDevice() {
  const char* d = std::getenv("HV_BENCH_DEVICE");
  return d ? hv::deviceFromName(d) : hv::fastestDevice();
}

struct Fixture {
  std::shared_ptr<hv::ModelBundle> bundle;
  std::unique_ptr<hv::Pipeline> pipeline;
  hv::HandCrop crop;
  hv::CameraIntrinsics intrinsics = hv::CameraIntrinsics::preset(hv::Dataset::Nyu);
  torch::Device device{torch::kCPU};

  static Fixture& get() {
    static Fixture f;
    return f;
  }
  Fixture() {
    hv::ModelBundleInfo info;
    if (const char* b = std::getenv("HV_BENCH_BACKBONE")) info.backbone = b;
    bundle = hv::ModelBundle::createRandom(info, 1);
    hv::PipelineOptions options;
    options.device = benchDevice();
    pipeline = std::make_unique<hv::Pipeline>(bundle, options);
    device = pipeline->device() == hv::Device::Cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
    hv::DepthFrame frame;
    frame.intrinsics = intrinsics;
    frame.depthMm.assign(640 * 480, 0.0f);
    for (int v = 160; v < 330; ++v) {
      for (int u = 250; u < 390; ++u) frame.depthMm[v * 640 + u] = 480.0f + 0.1f * (v - 240) + 0.05f * (u - 320);
    }
    crop = hv::HandCrop::fromFrame(frame, {320, 245, 490}, Eigen::Vector3d::Constant(280));
  }
  void sync() const {
    if (device.is_cuda()) torch::cuda::synchronize();
  }
};

void A2J(benchmark::State& state) {
  Fixture& f = Fixture::get();
  torch::InferenceMode inference;
  const torch::Tensor input = torch::randn({state.range(0), 3, 176, 176}, torch::TensorOptions().device(f.device));
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.bundle->networks().a2j->forward(input).joints.data_ptr());
    f.sync();
  }
  state.counters["views/s"] =
      benchmark::Counter(double(state.iterations()) * state.range(0), benchmark::Counter::kIsRate);
}
BENCHMARK(A2J)->Arg(1)->Arg(25)->Unit(benchmark::kMillisecond)->UseRealTime();

void Teacher(benchmark::State& state) {
  Fixture& f = Fixture::get();
  torch::InferenceMode inference;
  const auto opts = torch::TensorOptions().device(f.device);
  const torch::Tensor cls = torch::randn({1, 25, 1936, 14}, opts), reg = torch::randn({1, 25, 1936, 14, 2}, opts),
                      dep = torch::randn({1, 25, 1936, 14}, opts);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.bundle->networks().teacher->forward(cls, reg, dep).logits.data_ptr());
    f.sync();
  }
}
BENCHMARK(Teacher)->Unit(benchmark::kMillisecond)->UseRealTime();

void Student(benchmark::State& state) {
  Fixture& f = Fixture::get();
  torch::InferenceMode inference;
  const torch::Tensor input = torch::rand({1, 3, 176, 176}, torch::TensorOptions().device(f.device)) * 500;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.bundle->networks().student->forward(input).data_ptr());
    f.sync();
  }
}
BENCHMARK(Student)->Unit(benchmark::kMillisecond)->UseRealTime();

void FullAnalysis(benchmark::State& state) {
  Fixture& f = Fixture::get();
  for (auto _ : state) benchmark::DoNotOptimize(f.pipeline->analyze(f.crop, f.intrinsics).teacherLogits.data());
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(FullAnalysis)->Unit(benchmark::kMillisecond)->UseRealTime();

// One frame through Pipeline::estimate with the given selector and range(0) views.
void EstimateFrames(benchmark::State& state, hv::Selector selector) {
  Fixture& f = Fixture::get();
  hv::SelectionOptions options;
  options.selector = selector;
  options.views = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(f.pipeline->estimate(f.crop, f.intrinsics, options).xyzMm.data());
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
void Uniform(benchmark::State& state) { EstimateFrames(state, hv::Selector::Uniform); }
void Light(benchmark::State& state) { EstimateFrames(state, hv::Selector::Student); }
BENCHMARK(Uniform)->Arg(25)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Light)->Arg(1)->Arg(3)->Arg(9)->Arg(15)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
