// The centre stage of `handview train`: crops around coarse centres of cluttered synthetic frames, each
// labelled with the offset to the ground-truth rule's centre; docs/training.md.
#include "hv/core/CentreRefiner.h"

#include "SeedMix.h"
#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/core/Version.h"
#include "nn/CentreRefinerNetwork.h"

#include <torch/torch.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

namespace hv {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Runs work(i) for i in [0, n) on every core; frames are generated one per thread.
template <typename Work>
void onEveryCore(int n, Work work) {
  std::atomic<int> next{0};
  auto run = [&] {
    SyntheticHand::SerialScope serial;
    for (int i = next++; i < n; i = next++) work(i);
  };
  std::vector<std::thread> threads;
  const int workers = std::max(1, std::min<int>(n, static_cast<int>(std::thread::hardware_concurrency())));
  for (int t = 1; t < workers; ++t) threads.emplace_back(run);
  run();
  for (std::thread& t : threads) t.join();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

CentreTrainingResult trainCentreRefiner(const CentreTrainingOptions& o,
                                        const std::function<void(const CentreTrainingProgress&)>& progress) {
  if (o.frames < 1 || o.cropsPerFrame < 1 || o.steps < 1 || o.batch < 1) {
    throw Error("centre training needs at least one frame, crop, step and a batch of one");
  }
  if (o.device == Device::Cuda && !cudaUsable()) {
    throw Error("CUDA was asked for, but this build or machine has no usable GPU (use --device cpu)");
  }
  const auto start = Clock::now();
  const SceneClutter clutter = SceneClutter::fromNames(o.clutter);
  HandLocator::Options lo;
  lo.cubeMm = o.locatorCubeMm;
  const HandLocator locator(lo);
  const JointLayout& layout = JointLayout::handView21();
  const int side = CentreRefiner::kInputSize, pixels = side * side;
  const double half = o.cubeMm / 2;

  // Training crops: the depth locator's centre (the mistakes the refiner must undo) and random offsets
  // from the true centre in three sizes (what the later steps and the near misses start from).
  SyntheticRecordingOptions ro;
  ro.frames = o.frames;
  ro.seed = o.seed;
  ro.clutter = clutter;
  const SyntheticRecording recording(ro);
  SyntheticRecordingOptions po = ro;
  po.clutter = SceneClutter();
  const SyntheticRecording plain(po);
  const size_t crops = static_cast<size_t>(o.frames) * o.cropsPerFrame;
  std::vector<float> inputs(crops * pixels), targets(crops * 3);
  std::vector<unsigned char> used(crops, 0);
  std::atomic<int> framesDone{0};
  if (progress) progress({0, o.frames, 0, 0, "data"});
  onEveryCore(o.frames, [&](int i) {
    const DepthFrame frame = o.plainEvery > 0 && i % o.plainEvery == 0 ? plain.frame(i) : recording.frame(i);
    const CameraIntrinsics& K = frame.intrinsics;
    const Eigen::Vector3d truth = layout.centreFromJoints(*frame.groundTruthXyzMm);
    std::mt19937_64 rng(mixSeed(o.seed ^ 0xce47e5ull, static_cast<std::uint64_t>(i)));
    std::normal_distribution<double> gauss(0, 1);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int k = 0; k < o.cropsPerFrame; ++k) {
      Eigen::Vector3d from;
      if (k == 0) {
        try {
          from = K.uvdToXyz(locator.locate(frame));
        } catch (const Error&) {
          continue;
        }
        if ((from - truth).norm() > 2 * o.cubeMm) continue;  // another object entirely: nothing to learn from
      } else {
        const double radius = (k % 3 == 1 ? 20.0 : k % 3 == 2 ? 50.0 : 100.0) * std::cbrt(unit(rng));
        Eigen::Vector3d dir(gauss(rng), gauss(rng), gauss(rng));
        from = truth + radius * dir.normalized();
      }
      const size_t slot = static_cast<size_t>(i) * o.cropsPerFrame + k;
      const std::vector<float> in = CentreRefiner::input(frame, K.xyzToUvd(from), o.cubeMm);
      std::copy(in.begin(), in.end(), inputs.begin() + static_cast<long>(slot * pixels));
      for (int c = 0; c < 3; ++c) targets[slot * 3 + c] = static_cast<float>((truth[c] - from[c]) / half);
      used[slot] = 1;
    }
    const int done = ++framesDone;
    if (progress && done % 100 == 0) progress({done, o.frames, 0, since(start), "data"});
  });
  std::vector<long> samples;
  for (size_t s = 0; s < crops; ++s) {
    if (used[s]) samples.push_back(static_cast<long>(s));
  }
  if (samples.empty()) throw Error("centre training: no usable crops in " + std::to_string(o.frames) + " frames");
  CentreTrainingResult result;
  result.trainingCrops = static_cast<int>(samples.size());
  result.dataTimeS = since(start);

  auto refiner = CentreRefiner::createRandom(o.cubeMm, o.iterations, o.seed);
  CentreNetImpl& net = *refiner->network().net;
  const torch::Device device = o.device == Device::Cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
  net.to(device);
  net.train();
  torch::optim::Adam adam(net.parameters(), torch::optim::AdamOptions(o.learningRate));
  const torch::Tensor allInputs =
      torch::from_blob(inputs.data(), {static_cast<long>(crops), 1, side, side}, torch::kFloat);
  const torch::Tensor allTargets = torch::from_blob(targets.data(), {static_cast<long>(crops), 3}, torch::kFloat);
  std::ostringstream log;
  log << "step,loss,lr,elapsed_s\n";
  std::mt19937_64 order(mixSeed(o.seed, 0xba7c4ull));
  const auto trainStart = Clock::now();
  int step = 0;
  double smoothed = 0;
  for (; step < o.steps; ++step) {
    if (o.maxTimeS > 0 && since(trainStart) > o.maxTimeS) break;
    // Step decay: a tenth of the rate for the last quarter.
    const double lr = step < o.steps * 3 / 4 ? o.learningRate : o.learningRate / 10;
    for (auto& group : adam.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    std::vector<long> pick(static_cast<size_t>(o.batch));
    std::uniform_int_distribution<size_t> any(0, samples.size() - 1);
    for (long& p : pick) p = samples[any(order)];
    const torch::Tensor index = torch::tensor(pick, torch::kLong);
    const torch::Tensor x = allInputs.index_select(0, index).to(device),
                        y = allTargets.index_select(0, index).to(device);
    adam.zero_grad();
    const torch::Tensor loss = torch::smooth_l1_loss(net.forward(x), y, at::Reduction::Mean, 0.05);
    loss.backward();
    adam.step();
    const double l = loss.item<double>();
    smoothed = step == 0 ? l : 0.98 * smoothed + 0.02 * l;
    log << step + 1 << "," << l << "," << lr << "," << since(start) << "\n";
    if (progress && (step + 1) % 50 == 0) progress({step + 1, o.steps, smoothed, since(start), "train"});
  }
  net.to(torch::kCPU);  // the refiner runs on the CPU, frame by frame
  net.eval();
  result.steps = step;

  // Held-out: the depth locator alone, then refined, on frames of another seed with the same clutter.
  SyntheticRecordingOptions ho = ro;
  ho.frames = o.heldOutFrames;
  ho.seed = o.heldOutSeed;
  if (o.heldOutFrames > 0) {
    if (progress) progress({step, o.steps, smoothed, since(start), "eval"});
    const SyntheticRecording heldOut(ho);
    std::vector<double> coarse(static_cast<size_t>(o.heldOutFrames), -1), refined(coarse.size(), -1);
    torch::set_num_threads(1);  // one frame per thread
    onEveryCore(o.heldOutFrames, [&](int i) {
      const DepthFrame frame = heldOut.frame(i);
      const CameraIntrinsics& K = frame.intrinsics;
      const Eigen::Vector3d truth = layout.centreFromJoints(*frame.groundTruthXyzMm);
      try {
        const Eigen::Vector3d c = locator.locate(frame);
        coarse[static_cast<size_t>(i)] = (K.uvdToXyz(c) - truth).norm();
        refined[static_cast<size_t>(i)] = (K.uvdToXyz(refiner->refine(frame, c)) - truth).norm();
      } catch (const Error&) {
      }
    });
    torch::set_num_threads(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    std::vector<double> a, b;
    for (size_t i = 0; i < coarse.size(); ++i) {
      if (coarse[i] < 0) continue;
      a.push_back(coarse[i]);
      b.push_back(refined[i]);
    }
    result.heldOutFrames = o.heldOutFrames;
    result.heldOutFailures = o.heldOutFrames - static_cast<int>(a.size());
    const auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? std::nan("") : s / v.size();
    };
    result.coarseMedianMm = median(a), result.coarseMeanMm = mean(a);
    result.refinedMedianMm = median(b), result.refinedMeanMm = mean(b);
    log << "# held-out " << o.heldOutFrames << " frames (seed " << o.heldOutSeed << "): depth locator median "
        << result.coarseMedianMm << " mm, refined median " << result.refinedMedianMm << " mm\n";
  }
  if (!o.logPath.empty()) AtomicFile::writeText(o.logPath, log.str());
  result.refiner = refiner;
  result.wallTimeS = since(start);
  return result;
}

}  // namespace hv
