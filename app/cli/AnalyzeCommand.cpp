#include "AnalyzeCommand.h"

#include "ProgressLine.h"
#include "hv/core/CameraIntrinsics.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/InstalledData.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/io/AnalysisFile.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/RecordingAnalyzer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace {

const int kTableViews[] = {1, 3, 9, 15, 25};
const hv::Selector kTableSelectors[] = {hv::Selector::Uniform, hv::Selector::Teacher, hv::Selector::Student};

std::string paperName(hv::Selector s) {
  return s == hv::Selector::Uniform ? "UNIFORM" : s == hv::Selector::Teacher ? "SELECT" : "LIGHT";
}

// "A:B" (B exclusive, either side may be empty) within [0, count).
std::pair<int, int> frameRange(const std::string& text, int count) {
  if (text.empty()) return {0, count};
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw CLI::ValidationError("--frames", "expects A:B, for example 0:100");
  try {
    const int a = colon == 0 ? 0 : std::stoi(text.substr(0, colon));
    const int b = colon + 1 == text.size() ? count : std::stoi(text.substr(colon + 1));
    if (a < 0 || b > count || a >= b) {
      throw CLI::ValidationError("--frames",
                                 text + " is not a range inside the recording's " + std::to_string(count) + " frames");
    }
    return {a, b};
  } catch (const std::logic_error&) {
    throw CLI::ValidationError("--frames", "expects whole numbers A:B, got " + text);
  }
}

std::pair<int, int> shardOf(const std::string& text) {
  if (text.empty()) return {0, 1};
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const int i = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
    if (n < 1 || i < 0 || i >= n) throw std::invalid_argument("range");
    return {i, n};
  } catch (const std::logic_error&) {
    throw CLI::ValidationError("--shard", "expects i/n with 0 <= i < n, for example 0/4, got " + text);
  }
}

// What a user checks first on a recording with ground truth: the joint error's spread and, when the
// crop was not centred on the ground truth, how far its centre was from the ground-truth rule's.
struct ErrorSummary {
  std::vector<double> joint, centreMm, centrePx;
  void add(const hv::FrameResult& r, const hv::CameraIntrinsics& camera) {
    if (!r.ok()) return;
    if (r.errorMm) joint.push_back(*r.errorMm);
    if (r.truthCentreUvd && r.centreBy != "gt") {
      centreMm.push_back((camera.uvdToXyz(r.centreUvd) - camera.uvdToXyz(*r.truthCentreUvd)).norm());
      centrePx.push_back((r.centreUvd - *r.truthCentreUvd).head<2>().norm());
    }
  }
  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? std::nan("") : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
  }
  int jointUnder(double mm) const {
    return static_cast<int>(std::count_if(joint.begin(), joint.end(), [&](double e) { return e < mm; }));
  }
  void describe(hv::Json& out) const {
    if (!joint.empty()) {
      out["median_error_mm"] = median(joint);
      out["frames_under_15mm"] = jointUnder(15);
    }
    if (centreMm.empty()) return;
    out["centre_error"]["frames"] = static_cast<int>(centreMm.size());
    out["centre_error"]["mean_mm"] = mean(centreMm);
    out["centre_error"]["median_mm"] = median(centreMm);
    out["centre_error"]["max_mm"] = *std::max_element(centreMm.begin(), centreMm.end());
    out["centre_error"]["mean_px"] = mean(centrePx);
    out["centre_error"]["median_px"] = median(centrePx);
    out["centre_error"]["max_px"] = *std::max_element(centrePx.begin(), centrePx.end());
  }
  // What the summary line adds: the joint error's median and frames under 15 mm, then the centre error.
  std::string line() const {
    std::string s;
    if (!joint.empty()) {
      s += " (median " + ProgressLine::fixed(median(joint), 2) + " mm, " + std::to_string(jointUnder(15)) + " of " +
           std::to_string(joint.size()) + " frames under 15 mm)";
    }
    if (!centreMm.empty()) {
      s += "; crop centre " + ProgressLine::fixed(median(centreMm), 1) + " mm (" +
           ProgressLine::fixed(median(centrePx), 1) + " px) from the ground truth's (median; mean " +
           ProgressLine::fixed(mean(centreMm), 1) + " mm, max " +
           ProgressLine::fixed(*std::max_element(centreMm.begin(), centreMm.end()), 1) + " mm)";
    }
    return s;
  }
};

}  // namespace

std::string defaultModelDirectory() { return hv::InstalledData::bundledModelDirectory(); }

AnalyzeCommand::AnalyzeCommand(CLI::App& app) {
  command_ = app.add_subcommand("analyze", "Estimate the pose in every frame of a recording");
  command_->footer(
      "Examples:\n"
      "  handview analyze resources/demo --json                        # summary: frames, mean error, timings\n"
      "  handview analyze rec --selector teacher --views 9 --out rec.json\n"
      "  handview analyze rec --shard 0/4 --out part0.json             # every 4th frame, from frame 0\n"
      "  handview analyze test2000 --table --json                      # UNIFORM/SELECT/LIGHT x N = 1..25\n"
      "  handview analyze test2000 --device cuda --batch 64 --precision bf16 --out bf16.json\n"
      "  handview analyze test2000 --device cuda --batch 8 --in-flight 3 --out light3.json   # 3 batches at once");
  command_->add_option("RECORDING", recording_, "A recording folder, a folder of depth PNGs or one PNG")->required();
  command_->add_option("--frames", frames_, "Frames A:B (B exclusive)");
  command_->add_option("--model", model_, "Model bundle (default: the bundled one)");
  command_->add_option("--device", device_, "cpu or cuda (default: the fastest available)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  command_->add_option("--selector", selector_, "uniform, teacher, student or random")
      ->check(CLI::IsMember({"uniform", "teacher", "student", "random"}));
  command_->add_option("--views", views_, "N, the views fused")->check(CLI::Range(1, 25));
  command_->add_option("--fusion", fusion_, "confidence or mean")->check(CLI::IsMember({"confidence", "mean"}));
  command_->add_option("--random-seed", randomSeed_, "Seed of the random selector");
  command_
      ->add_option("--locator", locator_,
                   "gt (ground-truth centre, the official rule), auto, or file:PATH (one centre per frame, "
                   "V2V-PoseNet's format) (default: gt when present)")
      ->check([](const std::string& name) {
        try {
          hv::locatorModeFromName(name);
          return std::string();
        } catch (const hv::Error& e) {
          return std::string(e.what());
        }
      });
  command_->add_option("--prefilter", prefilter_, "Flying-pixel removal on the crop: none, statistical or radius (PCL)")
      ->check(CLI::IsMember({"none", "statistical", "radius"}));
  command_->add_option("--camera", camera_, "Camera preset for PNG folders")->check(CLI::IsMember(hv::datasetNames()));
  command_->add_option("--out", out_,
                       "Per-frame results: .json, .csv, .txt (UVD) or .h5 (every frame's full analysis, HDF5)");
  command_->add_option("--format", format_, "json, csv, uvd or h5 (default: from the --out extension)")
      ->check(CLI::IsMember({"json", "csv", "uvd", "h5"}));
  command_->add_option("--batch", batch_, "CUDA: frames per GPU batch (default 32); the CPU goes frame by frame")
      ->check(CLI::PositiveNumber);
  gpu_.addTo(*command_);
  command_->add_flag("--full", full_, "Put both nets' logits and all 25 views' joints into the JSON results");
  command_->add_option("--shard", shard_, "i/n: only frames A+i, A+i+n, ... (merge the parts with handview merge)");
  command_->add_flag("--table", table_,
                     "Mean error of UNIFORM, SELECT and LIGHT for N = 1, 3, 9, 15, 25 (needs ground truth)");
  command_->add_flag("--json", json_, "Print one JSON document");
  command_->add_flag("--quiet", quiet_, "No progress on stderr");
}

int AnalyzeCommand::run() const {
  hv::RecordingAnalyzerOptions options;
  options.selection.selector = hv::selectorFromName(selector_);
  options.selection.views = views_;
  options.selection.fusion = hv::fusionFromName(fusion_);
  options.selection.randomSeed = randomSeed_;
  options.setLocator(locator_);
  options.fullAnalysis = full_ || table_;
  options.prefilter.method = hv::CropOutlierFilterOptions::methodFromName(prefilter_);
  try {
    options.selection.validate();
  } catch (const hv::Error& e) {
    throw CLI::ValidationError("--views", e.what());
  }
  std::string format = format_;
  if (!out_.empty() && format.empty()) {
    const std::string ext = hv::FileSystem::extension(out_);
    format = ext == ".csv" ? "csv" : ext == ".txt" ? "uvd" : ext == ".json" ? "json" : ext == ".h5" ? "h5" : "";
    if (format.empty()) throw CLI::ValidationError("--out", out_ + ": use .json, .h5, .csv or .txt, or say --format");
  }
  if (!format.empty() && out_.empty()) throw CLI::ValidationError("--format", "needs --out FILE");
  // The large-run file holds every frame's full analysis: what the studio needs for any selector and N.
  const bool h5 = format == "h5";
  if (h5) options.fullAnalysis = true;

  const auto [shard, shards] = shardOf(shard_);
  std::optional<hv::CameraIntrinsics> camera;
  if (!camera_.empty()) camera = hv::CameraIntrinsics::preset(hv::datasetFromName(camera_));
  const auto recording = hv::openRecording(recording_, camera);
  const auto [first, last] = frameRange(frames_, recording->frameCount());
  const auto bundle = hv::ModelBundle::load(model_.empty() ? defaultModelDirectory() : model_);
  if (options.selection.selector == hv::Selector::Student && !bundle->info().hasStudent) {
    throw hv::Error(bundle->directory() + ": this model has no student network; use --selector teacher or uniform");
  }
  const hv::Device device = device_.empty() ? hv::fastestDevice() : hv::deviceFromName(device_);
  const hv::Pipeline pipeline(bundle, gpu_.pipelineOptions(device, false));
  hv::RecordingAnalyzer analyzer(pipeline, *recording, options);
  hv::FrameResults results = analyzer.header();
  ErrorSummary summary;
  if (shards > 1) results.shard = shard_;
  std::vector<int> indices;
  for (int i = first + shard; i < last; i += shards) indices.push_back(i);
  std::unique_ptr<hv::AnalysisFileWriter> h5Writer;
  if (h5) {
    hv::AnalysisFileHeader header;
    header.recording = results.recording;
    header.model = results.model;
    header.jointLayout = results.jointLayout;
    header.camera = results.camera;
    header.options = results.options;
    header.shard = results.shard;
    header.recordingFrames = recording->frameCount();
    header.joints = bundle->jointCount();
    h5Writer = std::make_unique<hv::AnalysisFileWriter>(out_, header);
  }

  // Table: the mean error of each (selector, N) over the frames with ground truth.
  std::map<std::pair<hv::Selector, int>, double> tableSum;
  int tableFrames = 0;
  const bool hasStudent = bundle->info().hasStudent;
  ProgressLine progress("analyze", static_cast<long>(indices.size()), quiet_);
  const bool automatic = options.locator == hv::LocatorMode::Automatic ||
                         (options.locator == hv::LocatorMode::Default && recording->jointLayout().empty());
  if (automatic && !analyzer.refinesCentres()) {
    progress.note(bundle->directory() + " has no learned centre refinement: the hand is found from depth alone");
  }
  int failed = 0;
  // The table needs every frame's full analysis; otherwise frames go in chunks of a batch per batch in flight.
  const size_t batch = table_ || options.fullAnalysis
                           ? 1
                           : static_cast<size_t>(batch_) * static_cast<size_t>(pipeline.batchesInFlight());
  const auto chunkAt = [&](size_t k) {
    return std::vector<int>(indices.begin() + static_cast<long>(std::min(indices.size(), k)),
                            indices.begin() + static_cast<long>(std::min(indices.size(), k + batch)));
  };
  int gpuBatchLimit = 0;
  for (size_t k = 0; k < indices.size(); k += batch) {
    const std::vector<int> chunk = chunkAt(k);
    std::vector<hv::FrameResult> chunkResults;
    hv::FrameAnalysis analysis;
    if (h5) {
      // One frame's analysis kept as numbers, written to the file and summarised by the same result().
      hv::AnalysedFrame kept = analyzer.analyzeAndKeep(chunk[0]);
      h5Writer->append(kept);
      if (table_) analysis = kept.analysis;
      chunkResults.push_back(kept.result(options.selection, false));
    } else if (table_) {
      chunkResults.push_back(analyzer.analyze(chunk[0], &analysis));
    } else {
      chunkResults = analyzer.analyzeBatch(chunk, chunkAt(k + batch));  // the next chunk is read meanwhile
    }
    if (analyzer.gpuBatchLimit() != gpuBatchLimit) {
      const size_t tried = gpuBatchLimit > 0 ? static_cast<size_t>(gpuBatchLimit) : static_cast<size_t>(batch_);
      gpuBatchLimit = analyzer.gpuBatchLimit();
      progress.note("the GPU had too little memory for batches of " + std::to_string(tried) +
                    " frames; going on with batches of " + std::to_string(gpuBatchLimit) + " (--batch sets it)");
    }
    for (hv::FrameResult& r : chunkResults) {
      summary.add(r, recording->intrinsics());
      if (!r.ok()) {
        ++failed;
        progress.note("no estimate for " + r.error);
      } else if (table_) {
        const auto truth = recording->frame(r.frame).groundTruthXyzMm;
        if (truth && r.errorMm) {
          ++tableFrames;
          for (hv::Selector s : kTableSelectors) {
            if (s == hv::Selector::Student && !hasStudent) continue;
            for (int n : kTableViews) {
              hv::SelectionOptions o;
              o.selector = s;
              o.views = n;
              o.fusion = options.selection.fusion;
              tableSum[{s, n}] += (hv::select(analysis, o).xyzMm - *truth).rowwise().norm().mean();
            }
          }
        }
      }
      results.frames.push_back(std::move(r));
    }
    const double mean = results.meanErrorMm();
    progress.update(static_cast<long>(results.frames.size()),
                    std::isfinite(mean) ? "mean error " + ProgressLine::fixed(mean, 2) + " mm" : "");
  }
  if (!out_.empty()) {
    if (format == "json") hv::FrameResults::writeJson(out_, results);
    if (format == "csv") hv::FrameResults::writeCsv(out_, results);
    if (format == "uvd") hv::FrameResults::writeUvd(out_, results);
    if (h5) h5Writer->commit();
  }
  const double mean = results.meanErrorMm();
  progress.finish(std::to_string(results.frames.size() - failed) + " of " + std::to_string(results.frames.size()) +
                  " frames estimated" +
                  (std::isfinite(mean) ? ", mean error " + ProgressLine::fixed(mean, 2) + " mm" : ""));
  if (table_ && tableFrames == 0)
    throw hv::Error(recording_ + ": --table needs frames with ground truth in the model's layout");

  const int analyzed = std::max(1, analyzer.analyzedFrames());
  const hv::StageTimings& t = analyzer.totalTimings();
  if (json_) {
    hv::Json out;
    out["recording"] = recording->name();
    out["model"] = bundle->info().name;
    out["device"] = hv::deviceName(device);
    out["options"] = results.options;
    out["frames"] = static_cast<int>(results.frames.size());
    out["failed_frames"] = failed;
    if (std::isfinite(mean)) out["mean_error_mm"] = mean;
    summary.describe(out);
    out["timings_ms"]["crop"] = t.cropMs / analyzed;
    out["timings_ms"]["render"] = t.renderMs / analyzed;
    out["timings_ms"]["a2j"] = t.a2jMs / analyzed;
    out["timings_ms"]["teacher"] = t.teacherMs / analyzed;
    out["timings_ms"]["student"] = t.studentMs / analyzed;
    out["timings_ms"]["fusion"] = t.fusionMs / analyzed;
    out["timings_ms"]["gpu_batch"] = t.batchMs / analyzed;
    if (gpuBatchLimit > 0) out["gpu_batch_limit"] = gpuBatchLimit;
    gpu_.describe(out, pipeline);
    out["timings_ms"]["total"] = t.totalMs() / analyzed;
    if (table_) {
      out["table"]["frames"] = tableFrames;
      for (const auto& [key, sum] : tableSum) {
        out["table"][paperName(key.first)][std::to_string(key.second)] = sum / tableFrames;
      }
    }
    if (!out_.empty()) out["out"] = out_;
    std::cout << out.dump(2) << "\n";
  } else if (table_) {
    std::cout << "mean joint error (mm) over " << tableFrames << " frames, " << bundle->info().name
              << ", crops centred by "
              << hv::readJson("options", [&] { return hv::jsonField<std::string>(results.options, "locator"); })
              << summary.line() << "\n";
    std::cout << std::left << std::setw(10) << "N";
    for (int n : kTableViews) std::cout << std::right << std::setw(9) << n;
    std::cout << "\n";
    for (hv::Selector s : kTableSelectors) {
      if (s == hv::Selector::Student && !hasStudent) continue;
      std::cout << std::left << std::setw(10) << paperName(s);
      for (int n : kTableViews)
        std::cout << std::right << std::setw(9) << ProgressLine::fixed(tableSum[{s, n}] / tableFrames, 2);
      std::cout << "\n";
    }
  } else {
    std::cout << results.frames.size() - failed << " of " << results.frames.size() << " frames estimated";
    if (std::isfinite(mean)) std::cout << ", mean joint error " << ProgressLine::fixed(mean, 2) << " mm";
    std::cout << summary.line();
    std::cout << ", " << ProgressLine::fixed(t.totalMs() / analyzed, 1) << " ms per frame on "
              << hv::deviceName(device);
    if (!out_.empty()) std::cout << "; results in " << out_;
    std::cout << "\n";
  }
  return failed == static_cast<int>(results.frames.size()) && !results.frames.empty() ? 1 : 0;
}

MergeCommand::MergeCommand(CLI::App& app) {
  command_ = app.add_subcommand("merge", "Join the results of analyze --shard runs into one file, in frame order");
  command_->footer(
      "Examples:\n  handview merge part0.json part1.json part2.json part3.json --out all.json   # or all.csv, all.txt\n"
      "  handview merge part0.h5 part1.h5 --out all.h5                               # large runs (or all.json)");
  command_->add_option("SHARD_FILES", shards_, "Results of analyze --shard i/n: all JSON or all .h5")->required();
  command_->add_option("--out", out_, "The merged results: .json, .csv or .txt (UVD); .h5 from .h5 shards")->required();
}

int MergeCommand::run() const {
  size_t h5 = 0;
  for (const std::string& path : shards_) h5 += hv::AnalysisFileReader::isHdf5(path);
  if (h5 != 0 && h5 != shards_.size()) throw hv::Error("merge: the shards must all be JSON or all .h5, not both");
  if (hv::FileSystem::extension(out_) == ".h5") {
    if (h5 == 0) throw hv::Error(out_ + ": an .h5 result is merged from .h5 shards (analyze --out part.h5)");
    hv::mergeAnalysisFiles(shards_, out_);
    std::cerr << "merge: " << hv::AnalysisFileReader(out_).size() << " frames from " << shards_.size() << " files into "
              << out_ << "\n";
    return 0;
  }
  std::vector<hv::FrameResults> parts;
  for (const std::string& path : shards_)
    parts.push_back(h5 ? hv::resultsOf(hv::AnalysisFileReader(path), true) : hv::FrameResults::readJson(path));
  const hv::FrameResults merged = hv::FrameResults::merge(parts, shards_);
  merged.write(out_);
  std::cerr << "merge: " << merged.frames.size() << " frames from " << parts.size() << " files into " << out_ << "\n";
  return 0;
}
