#include "hv/io/RecordingAnalyzer.h"

#include "hv/core/CentreRefiner.h"
#include "hv/core/Error.h"
#include "hv/core/HandCrop.h"
#include "hv/core/JointLayout.h"

#include "hv/core/SyntheticHand.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <iterator>
#include <thread>

namespace hv {

LocatorMode locatorModeFromName(const std::string& name) {
  if (name == "default") return LocatorMode::Default;
  if (name == "gt") return LocatorMode::GroundTruth;
  if (name == "auto") return LocatorMode::Automatic;
  if (name.rfind("file:", 0) == 0 && name.size() > 5) return LocatorMode::File;
  throw Error("unknown hand locator '" + name + "' (known: gt, auto, file:PATH)");
}

void RecordingAnalyzerOptions::setLocator(const std::string& name) {
  locator = locatorModeFromName(name);
  centreFile = locator == LocatorMode::File ? name.substr(5) : std::string();
}

std::string locatorModeName(LocatorMode mode) {
  switch (mode) {
    case LocatorMode::GroundTruth:
      return "gt";
    case LocatorMode::Automatic:
      return "auto";
    case LocatorMode::File:
      return "file";
    case LocatorMode::Default:
      break;
  }
  return "default";
}

namespace {
HandLocator::Options locatorOptions(const ModelBundle& bundle) {
  HandLocator::Options o;
  o.cubeMm = bundle.info().cubeMm.x();
  return o;
}
}  // namespace

RecordingAnalyzer::RecordingAnalyzer(const Pipeline& pipeline, const RecordingSource& recording,
                                     RecordingAnalyzerOptions options)
    : pipeline_(pipeline), recording_(recording), options_(options), locator_(locatorOptions(pipeline.bundle())) {
  options_.selection.validate();
  if (!recording_.jointLayout().empty() && options_.locator != LocatorMode::Automatic) {
    // The ground-truth centre rule needs the recording's own layout; comparing needs the model's.
    JointLayout::byName(recording_.jointLayout());
  }
  if (options_.locator == LocatorMode::GroundTruth && recording_.jointLayout().empty()) {
    throw Error(recording_.name() + ": has no ground truth, so --locator gt cannot centre the crops (use auto)");
  }
  if (options_.locator == LocatorMode::File) centres_ = CentreFile::read(options_.centreFile, recording_.frameCount());
}

bool RecordingAnalyzer::refinesCentres() const { return pipeline_.bundle().centreRefiner() != nullptr; }

void RecordingAnalyzer::seed(int index, int u, int v) {
  const std::lock_guard<std::mutex> lock(seedsMutex_);
  seeds_[index] = {u, v};
}

FrameResults RecordingAnalyzer::header() const {
  FrameResults r;
  r.recording = recording_.name();
  r.model = pipeline_.bundle().info().name;
  r.jointLayout = pipeline_.bundle().info().jointLayout;
  r.camera = recording_.intrinsics();
  r.options["selector"] = selectorName(options_.selection.selector);
  r.options["views"] = options_.selection.views;
  r.options["fusion"] = fusionName(options_.selection.fusion);
  r.options["locator"] =
      options_.locator == LocatorMode::File ? "file:" + options_.centreFile : locatorModeName(options_.locator);
  if (options_.prefilter.method != CropOutlierFilterOptions::Method::None) {
    r.options["prefilter"] =
        options_.prefilter.method == CropOutlierFilterOptions::Method::Statistical ? "statistical" : "radius";
  }
  if (options_.selection.selector == Selector::Random) {
    r.options["random_seed"] = static_cast<std::int64_t>(options_.selection.randomSeed);
  }
  return r;
}

void RecordingAnalyzer::read(int index, FrameResult& result, DepthFrame& frame) const {
  result.frame = index;
  result.name = "frame " + std::to_string(index);
  frame = recording_.frame(index);
  frame.validate();
  result.name = frame.name;
}

RecordingAnalyzer::FramesRead RecordingAnalyzer::readAll(const std::vector<int>& indices) const {
  FramesRead out;
  out.indices = indices;
  out.results.resize(indices.size());
  out.frames.resize(indices.size());
  out.failures.resize(indices.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    SyntheticHand::SerialScope serial;  // one synthetic frame per thread, not every core on each
    for (size_t k = next++; k < indices.size(); k = next++) {
      try {
        read(indices[k], out.results[k], out.frames[k]);
      } catch (...) {
        out.failures[k] = std::current_exception();
      }
    }
  };
  const size_t workers = std::min<size_t>(indices.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (size_t t = 1; t < workers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  return out;
}

HandCrop RecordingAnalyzer::centreAndCrop(FrameResult& result, const DepthFrame& frame) {
  const int index = result.frame;
  Eigen::Vector3d centre;
  if (frame.groundTruthXyzMm && !frame.layoutName.empty()) {
    result.truthCentreUvd = HandLocator::fromGroundTruth(frame, JointLayout::byName(frame.layoutName));
  }
  const bool useTruth = (options_.locator == LocatorMode::Default || options_.locator == LocatorMode::GroundTruth) &&
                        result.truthCentreUvd;
  std::optional<std::pair<int, int>> seed;
  {
    const std::lock_guard<std::mutex> lock(seedsMutex_);
    if (const auto it = seeds_.find(index); it != seeds_.end()) seed = it->second;
  }
  if (seed) {
    centre = locator_.fromSeedPixel(frame, seed->first, seed->second);
    if (const auto& refiner = pipeline_.bundle().centreRefiner()) centre = refiner->refine(frame, centre);
    result.centreBy = "seed";
  } else if (useTruth) {
    centre = *result.truthCentreUvd;
    result.centreBy = "gt";
  } else if (options_.locator == LocatorMode::GroundTruth) {
    throw Error(frame.name + ": has no ground truth to centre on");
  } else if (options_.locator == LocatorMode::File) {
    const auto c = centres_->uvd(index, frame.intrinsics);
    if (!c)
      throw Error(frame.name + ": " + centres_->path() + ":" + std::to_string(index + 1) + " says invalid (no centre)");
    centre = *c;
    result.centreBy = "file";
  } else {
    const bool follow = previousCentre_ && previousIndex_ == index - 1;
    centre = locator_.locate(frame, follow ? previousCentre_ : std::nullopt);
    result.centreBy = "depth";
    if (const auto& refiner = pipeline_.bundle().centreRefiner()) {
      centre = refiner->refine(frame, centre);
      result.centreBy = "refined";
    }
  }
  previousCentre_ = centre;
  previousIndex_ = index;
  result.centreUvd = centre;
  const auto cropStart = std::chrono::steady_clock::now();
  HandCrop crop = HandCrop::fromFrame(frame, centre, pipeline_.bundle().info().cubeMm);
  CropOutlierFilter::apply(crop, frame.intrinsics, options_.prefilter);
  timings_.cropMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cropStart).count();
  return crop;
}

void RecordingAnalyzer::fail(FrameResult& result, const Error& error) {
  result.error = error.what();
  previousCentre_.reset();  // the automatic locator searches afresh after a gap
}

void RecordingAnalyzer::finish(FrameResult& result, const DepthFrame& frame, const Estimate& estimate) {
  result.views = estimate.views;
  result.weights = estimate.weights;
  result.xyzMm = estimate.xyzMm;
  if (frame.groundTruthXyzMm && frame.layoutName == pipeline_.bundle().info().jointLayout) {
    result.errorMm = (estimate.xyzMm - *frame.groundTruthXyzMm).rowwise().norm().mean();
  }
  ++analyzed_;
}

FrameResult RecordingAnalyzer::analyze(int index, FrameAnalysis* analysisOut,
                                       std::optional<Eigen::MatrixX3d>* truthOut) {
  FrameResult result;
  DepthFrame frame;
  try {
    read(index, result, frame);
  } catch (const Error& e) {
    fail(result, e);
    return result;
  }
  estimateOne(result, frame, analysisOut);
  if (truthOut && frame.groundTruthXyzMm && frame.layoutName == pipeline_.bundle().info().jointLayout)
    *truthOut = *frame.groundTruthXyzMm;
  return result;
}

AnalysedFrame RecordingAnalyzer::analyzeAndKeep(int index) {
  FrameAnalysis analysis;
  std::optional<Eigen::MatrixX3d> truth;
  FrameResult r = analyze(index, &analysis, &truth);
  if (!r.ok()) return AnalysedFrame::failed(index, r.name, r.error);
  return AnalysedFrame::keep(index, r.name, std::move(analysis), std::move(truth));
}

void RecordingAnalyzer::estimateOne(FrameResult& result, const DepthFrame& frame, FrameAnalysis* analysisOut) {
  try {
    const HandCrop crop = centreAndCrop(result, frame);
    Estimate estimate;
    if (options_.fullAnalysis || analysisOut) {
      FrameAnalysis a = pipeline_.analyze(crop, frame.intrinsics);
      estimate = select(a, options_.selection);
      timings_ += a.timings;  // its crop time is 0: the crop was made above
      if (options_.fullAnalysis) {
        result.teacherLogits = a.teacherLogits;
        result.studentLogits = a.studentLogits;
        result.uniformTeacherLogits = AnalysedFrame::uniformBelow25(a);
        for (const ViewJoints& v : a.views) result.viewXyzMm.push_back(v.xyzMm);
      }
      if (analysisOut) *analysisOut = std::move(a);
    } else {
      StageTimings t;
      estimate = pipeline_.estimate(crop, frame.intrinsics, options_.selection, &t);
      timings_ += t;
    }
    finish(result, frame, estimate);
  } catch (const Error& e) {
    fail(result, e);
  }
}

RecordingAnalyzer::~RecordingAnalyzer() {
  if (prefetch_.valid()) prefetch_.wait();  // it reads the recording, which may go when this does
}

std::vector<FrameResult> RecordingAnalyzer::analyzeBatch(const std::vector<int>& indices,
                                                         const std::vector<int>& next) {
  // Reading (decoding images, generating synthetic frames) is most of the host's work: on every core, and
  // for the next batch while this one is estimated. Everything after it goes in frame order, so that the
  // automatic locator can follow the hand.
  FramesRead input;
  if (prefetch_.valid()) input = prefetch_.get();
  if (input.indices != indices) input = readAll(indices);
  if (!next.empty()) prefetch_ = std::async(std::launch::async, [this, next] { return readAll(next); });
  std::vector<FrameResult>& results = input.results;
  const std::vector<DepthFrame>& frames = input.frames;
  const std::vector<std::exception_ptr>& failures = input.failures;
  const bool batched =
      !options_.fullAnalysis && pipeline_.device() == Device::Cuda && options_.selection.selector != Selector::Random;
  std::vector<HandCrop> crops;
  std::vector<CameraIntrinsics> cameras;
  std::vector<size_t> slots;  // results[slots[j]] is crops[j]'s frame
  for (size_t k = 0; k < indices.size(); ++k) {
    try {
      if (failures[k]) std::rethrow_exception(failures[k]);
      if (!batched) {
        estimateOne(results[k], frames[k], nullptr);
        continue;
      }
      crops.push_back(centreAndCrop(results[k], frames[k]));
      cameras.push_back(frames[k].intrinsics);
      slots.push_back(k);
    } catch (const Error& e) {
      fail(results[k], e);
    }
  }
  if (crops.empty()) return std::move(results);
  try {
    const auto start = std::chrono::steady_clock::now();
    // The crops go to the GPU in batches of an equal share per lane of the pipeline (at most gpuBatchLimit_
    // frames once a batch found too little memory): up to one per lane is started before the first is
    // finished, so that they run side by side. A batch the GPU has no memory for is retried in halves, with
    // those started after it, and later batches keep to what fitted.
    const size_t lanes = static_cast<size_t>(pipeline_.batchesInFlight());
    std::vector<Estimate> estimates;
    for (size_t from = 0; from < crops.size();) {
      size_t per = (crops.size() + lanes - 1) / lanes, trying = 0;
      if (gpuBatchLimit_ > 0) per = std::min(per, static_cast<size_t>(gpuBatchLimit_));
      const auto slice = [](const auto& all, size_t at, size_t n) {
        return std::vector(all.begin() + static_cast<long>(at), all.begin() + static_cast<long>(at + n));
      };
      try {
        std::vector<std::pair<size_t, BatchInFlight>> round;
        for (size_t at = from; at < crops.size() && round.size() < lanes; at += trying) {
          trying = std::min(per, crops.size() - at);
          round.emplace_back(trying, trying == crops.size()
                                         ? pipeline_.startBatch(crops, cameras, options_.selection)
                                         : pipeline_.startBatch(slice(crops, at, trying), slice(cameras, at, trying),
                                                                options_.selection));
        }
        for (auto& [count, batch] : round) {
          trying = count;
          std::vector<Estimate> part = pipeline_.finishBatch(batch);
          std::move(part.begin(), part.end(), std::back_inserter(estimates));
          from += count;
        }
      } catch (const GpuMemoryError&) {
        if (trying == 1) throw;
        gpuBatchLimit_ = static_cast<int>((trying + 1) / 2);
      }
    }
    timings_.batchMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (size_t j = 0; j < slots.size(); ++j) finish(results[slots[j]], frames[slots[j]], estimates[j]);
  } catch (const Error& e) {
    for (size_t k : slots) results[k].error = results[k].name + ": " + e.what();
  }
  return std::move(results);
}

}  // namespace hv
