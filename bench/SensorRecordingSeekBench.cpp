// Jumping to a frame of a ten-minute sensor recording (18 000 frames at 30 fps), as the studio's timeline
// does, and opening it (which indexes every frame): an Azure Kinect .mkv (NFOV_2X2BINNED, 3.3 GB) and a
// RealSense .bag (424 x 240, LZ4-compressed chunks as RealSense Viewer writes them), both generated first
// under $TMPDIR and removed at the end. Target (issue 30): a jump within 50 ms. HV_BENCH_SENSOR_FRAMES
// changes the length.
#include "../tests/io/AzureKinectTestFile.h"
#include "../tests/io/RealSenseBagTestFile.h"
#include "hv/core/FileSystem.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/io/AzureKinectRecording.h"
#include "hv/io/RealSenseBagRecording.h"

#include <benchmark/benchmark.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

namespace {

int frameCount() {
  const char* frames = std::getenv("HV_BENCH_SENSOR_FRAMES");
  return frames ? std::max(1, std::atoi(frames)) : 18000;
}

// Thirty synthetic hand frames, repeated: every frame holds a hand, and making them costs seconds, not minutes.
std::vector<std::uint16_t> handFrame(int i, int width, int height) {
  static const hv::SyntheticRecording hands([] {
    hv::SyntheticRecordingOptions o;
    o.frames = 30;
    o.sequence = true;
    return o;
  }());
  static std::vector<hv::DepthFrame> frames;
  if (frames.empty())
    for (int k = 0; k < 30; ++k) frames.push_back(hands.frame(k));
  const hv::DepthFrame& f = frames[static_cast<size_t>(i) % frames.size()];
  std::vector<std::uint16_t> mm(static_cast<size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {  // the middle of the 640 x 480 frame, at half resolution
      const int uf = std::clamp(320 - width + 2 * u, 0, 639), vf = std::clamp(240 - height + 2 * v, 0, 479);
      mm[static_cast<size_t>(v) * width + u] = static_cast<std::uint16_t>(std::lround(f.at(uf, vf)));
    }
  }
  return mm;
}

struct Files {
  std::string dir, mkv, bag;
  static Files& get() {
    static Files files;
    return files;
  }
  Files() {
    dir = hv::FileSystem::join(hv::FileSystem::temporaryDirectory(), "hv_bench_sensor_" + std::to_string(::getpid()));
    hv::FileSystem::makeDirectories(dir);
    mkv = hv::FileSystem::join(dir, "ten-minutes.mkv");
    bag = hv::FileSystem::join(dir, "ten-minutes.bag");
    hv::test::AzureKinectTestFile kinect;
    kinect.width = 320, kinect.height = 288, kinect.depthMode = "NFOV_2X2BINNED";
    kinect.write(mkv, frameCount(), [](int i) { return handFrame(i, 320, 288); });
    hv::test::RealSenseBagTestFile realsense;
    realsense.camera.width = 424, realsense.camera.height = 240;
    realsense.camera.fx = realsense.camera.fy = 213, realsense.camera.u0 = 211.5, realsense.camera.v0 = 119.5;
    realsense.lz4 = true;
    realsense.colourStream = false;
    realsense.write(bag, frameCount(), [](int i) { return handFrame(i, 424, 240); });
  }
  ~Files() { hv::FileSystem::removeAll(dir); }
};

template <class Recording>
void jump(benchmark::State& state, const std::string& path) {
  const Recording recording(path);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> index(0, recording.frameCount() - 1);
  for (auto _ : state) benchmark::DoNotOptimize(recording.frame(index(random)).depthMm.data());
  state.counters["frames"] = recording.frameCount();
}

template <class Recording>
void open(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    const Recording recording(path);
    benchmark::DoNotOptimize(recording.frameCount());
  }
}

void BM_AzureKinectJump(benchmark::State& state) { jump<hv::AzureKinectRecording>(state, Files::get().mkv); }
void BM_AzureKinectOpen(benchmark::State& state) { open<hv::AzureKinectRecording>(state, Files::get().mkv); }
void BM_RealSenseJump(benchmark::State& state) { jump<hv::RealSenseBagRecording>(state, Files::get().bag); }
void BM_RealSenseOpen(benchmark::State& state) { open<hv::RealSenseBagRecording>(state, Files::get().bag); }

}  // namespace

BENCHMARK(BM_AzureKinectJump)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AzureKinectOpen)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RealSenseJump)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RealSenseOpen)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
