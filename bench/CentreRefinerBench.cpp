// The automatic hand centre per frame on the CPU: the depth locator, the learned refinement (its
// trained number of steps) and both, on cluttered synthetic frames. The refiner is the bundled model's
// (HV_BENCH_MODEL, default models/handview-synth-r18) when it has one, else an untrained one of the same
// size: the cost is the same. Target (issue 29): refinement within 20 ms per frame on 2 cores.
#include "hv/core/CentreRefiner.h"
#include "hv/core/HandLocator.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/SyntheticRecording.h"

#include <benchmark/benchmark.h>
#include <torch/torch.h>
#include <cstdlib>

namespace {

struct Fixture {
  std::vector<hv::DepthFrame> frames;
  std::vector<Eigen::Vector3d> coarse;
  std::shared_ptr<const hv::CentreRefiner> refiner;
  hv::HandLocator locator;

  static Fixture& get() {
    static Fixture f;
    return f;
  }
  Fixture() {
    const char* model = std::getenv("HV_BENCH_MODEL");
    try {
      refiner = hv::ModelBundle::load(model ? model : HV_SOURCE_DIR "/models/handview-synth-r18")->centreRefiner();
    } catch (const std::exception&) {
    }
    if (!refiner) refiner = hv::CentreRefiner::createRandom(308, 3, 1);
    hv::SyntheticRecordingOptions o;
    o.frames = 16;
    o.seed = 5;
    o.clutter = hv::SceneClutter::fromNames("all");
    const hv::SyntheticRecording recording(o);
    hv::HandLocator::Options lo;
    lo.cubeMm = 280;
    locator = hv::HandLocator(lo);
    for (int i = 0; i < o.frames; ++i) {
      hv::DepthFrame f = recording.frame(i);
      try {
        coarse.push_back(locator.locate(f));
        frames.push_back(std::move(f));
      } catch (const std::exception&) {
      }
    }
  }
};

void BM_DepthLocator(benchmark::State& state) {
  Fixture& f = Fixture::get();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.locator.locate(f.frames[k++ % f.frames.size()]));
  }
}

void BM_Refinement(benchmark::State& state) {
  Fixture& f = Fixture::get();
  torch::set_num_threads(static_cast<int>(state.range(0)));
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % f.frames.size();
    benchmark::DoNotOptimize(f.refiner->refine(f.frames[i], f.coarse[i]));
  }
  state.SetLabel(std::to_string(f.refiner->iterations()) + " steps, " + std::to_string(f.refiner->parameterCount()) +
                 " parameters");
}

void BM_LocateAndRefine(benchmark::State& state) {
  Fixture& f = Fixture::get();
  torch::set_num_threads(2);
  size_t k = 0;
  for (auto _ : state) {
    const hv::DepthFrame& frame = f.frames[k++ % f.frames.size()];
    benchmark::DoNotOptimize(f.refiner->refine(frame, f.locator.locate(frame)));
  }
}

BENCHMARK(BM_DepthLocator)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Refinement)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocateAndRefine)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
