// Building training sets: crops at the ground-truth centre, frames without a valid hand skipped.
#include "hv/core/TrainingSet.h"

#include "SeedMix.h"
#include "hv/core/Error.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticRecording.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

namespace hv {
namespace {

std::optional<TrainingSample> sampleOf(const DepthFrame& frame, const std::string& layoutName,
                                       const Eigen::Vector3d& cubeMm,
                                       const Eigen::Vector3d& jitterMm = Eigen::Vector3d::Zero()) {
  if (!frame.groundTruthXyzMm)
    throw Error(frame.name + ": training needs ground-truth joints, and this frame has none");
  if (frame.layoutName != layoutName) {
    throw Error(frame.name + ": its joints are in the " + frame.layoutName + " layout, but the model predicts " +
                layoutName);
  }
  Eigen::Vector3d centre = HandLocator::fromGroundTruth(frame, JointLayout::byName(layoutName));
  if (!jitterMm.isZero()) centre = frame.intrinsics.xyzToUvd(frame.intrinsics.uvdToXyz(centre) + jitterMm);
  try {
    return TrainingSample{HandCrop::fromFrame(frame, centre, cubeMm), frame.intrinsics, *frame.groundTruthXyzMm};
  } catch (const Error&) {
    return std::nullopt;  // no valid hand inside the cube
  }
}

}  // namespace

Eigen::Vector3d TrainingSet::centreJitter(int index, double centreJitterMm) {
  if (centreJitterMm <= 0) return Eigen::Vector3d::Zero();
  std::mt19937_64 rng(mixSeed(0x6A177E5ull, static_cast<std::uint64_t>(index)));
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::Vector3d d;
  do d = {unit(rng), unit(rng), unit(rng)};
  while (d.squaredNorm() > 1);
  return centreJitterMm * d;
}

TrainingSet::TrainingSet(std::string layoutName, Eigen::Vector3d cubeMm)
    : layoutName_(std::move(layoutName)), cubeMm_(cubeMm) {
  JointLayout::byName(layoutName_);
}

bool TrainingSet::add(const DepthFrame& frame, const Eigen::Vector3d& centreOffsetMm) {
  std::optional<TrainingSample> s = sampleOf(frame, layoutName_, cubeMm_, centreOffsetMm);
  if (!s) {
    ++skipped_;
    return false;
  }
  samples_.push_back(std::move(*s));
  return true;
}

TrainingSet TrainingSet::fromSynthetic(const SyntheticRecording& recording, const Eigen::Vector3d& cubeMm, int first,
                                       int count, double centreJitterMm) {
  if (first < 0 || count < 0 || first + count > recording.frameCount()) {
    throw Error("synthetic frames " + std::to_string(first) + ".." + std::to_string(first + count) + " exceed the " +
                std::to_string(recording.frameCount()) + "-frame recording");
  }
  const std::string layout = JointLayout::handView21().name;
  std::vector<std::optional<TrainingSample>> made(static_cast<size_t>(count));
  // One frame per thread on plain threads, each tracing its rows serially: OpenMP here ran at a third of
  // the cores on the GPU machine, whose PyTorch brings its own OpenMP runtime.
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureLock;
  auto work = [&] {
    SyntheticHand::SerialScope serial;
    for (int i = next++; i < count; i = next++) {
      try {
        made[static_cast<size_t>(i)] =
            sampleOf(recording.frame(first + i), layout, cubeMm, centreJitter(first + i, centreJitterMm));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failureLock);
        failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const unsigned workers =
      std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), static_cast<unsigned>(count)));
  for (unsigned t = 1; t < workers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  TrainingSet set(layout, cubeMm);
  for (std::optional<TrainingSample>& s : made) {
    if (s) {
      set.samples_.push_back(std::move(*s));
    } else {
      ++set.skipped_;
    }
  }
  return set;
}

TrainingSet TrainingSet::fromFrames(int count, const std::function<DepthFrame(int)>& frameAt,
                                    const std::string& layoutName, const Eigen::Vector3d& cubeMm,
                                    double centreJitterMm) {
  TrainingSet set(layoutName, cubeMm);
  for (int i = 0; i < count; ++i) set.add(frameAt(i), centreJitter(i, centreJitterMm));
  return set;
}

}  // namespace hv
