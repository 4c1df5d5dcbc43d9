// Frame after frame of a recording through the pipeline into FrameResults: the one loop behind
// `handview analyze` and the studio's result export, so that both give the same joints.
#pragma once

#include "hv/core/Error.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/HandLocator.h"
#include "hv/core/Pipeline.h"
#include "hv/core/ViewSelection.h"
#include "hv/io/AnalysedFrame.h"
#include "hv/io/CentreFile.h"
#include "hv/io/CropOutlierFilter.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/RecordingSource.h"

#include <exception>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace hv {

// Default: ground truth when the frame has it. File: a per-frame centre file (CentreFile).
enum class LocatorMode { Default, GroundTruth, Automatic, File };
LocatorMode locatorModeFromName(const std::string& name);  // "default", "gt", "auto", "file:PATH"
std::string locatorModeName(LocatorMode mode);

struct RecordingAnalyzerOptions {
  SelectionOptions selection;
  LocatorMode locator = LocatorMode::Default;
  std::string centreFile;  // LocatorMode::File: its path
  // "default", "gt", "auto" or "file:PATH": sets locator and centreFile; hv::Error for anything else.
  void setLocator(const std::string& name);
  bool fullAnalysis = false;           // all 25 views, both nets' logits and per-view joints in every result
  CropOutlierFilterOptions prefilter;  // flying-pixel removal on the crop before its views are rendered
};

class RecordingAnalyzer {
 public:
  RecordingAnalyzer(const Pipeline& pipeline, const RecordingSource& recording, RecordingAnalyzerOptions options);
  ~RecordingAnalyzer();
  RecordingAnalyzer(const RecordingAnalyzer&) = delete;
  RecordingAnalyzer& operator=(const RecordingAnalyzer&) = delete;

  // Frame `index`; a frame that cannot be read or has no hand in view gets a result with `error` set
  // (the message names the frame). `analysis` receives the full analysis when it ran, `truthXyzMm` the
  // frame's ground truth when it has one in the model's joint layout (what errorMm was measured against).
  FrameResult analyze(int index, FrameAnalysis* analysis = nullptr,
                      std::optional<Eigen::MatrixX3d>* truthXyzMm = nullptr);
  // analyze() kept as numbers (AnalysedFrame::keep), a failure with its reason.
  AnalysedFrame analyzeAndKeep(int index);
  const RecordingAnalyzerOptions& options() const { return options_; }
  // Frames `indices` in order, as analyze() gives them one by one. Their frames are read on every core
  // (the recording's frame() must allow that); with the pipeline on CUDA (and no full analysis asked for)
  // their crops go through the GPU together (Pipeline::startBatch), in its batch precision, split in equal
  // batches over the pipeline's batchesInFlight(), which then run side by side. The automatic
  // locator still follows the hand from frame to frame. `next`, the batch that the following call will
  // ask for, is read in the background meanwhile (a following call for other frames reads its own).
  std::vector<FrameResult> analyzeBatch(const std::vector<int>& indices, const std::vector<int>& next = {});
  // An empty FrameResults with this run's header (recording, model, layout, camera, options).
  FrameResults header() const;
  const StageTimings& totalTimings() const { return timings_; }
  // Whether the automatic locator refines its centres with the model's learned refinement (else depth alone).
  bool refinesCentres() const;
  // A user's seed for frame `index`: pixel (u, v) on the hand. From now on that frame is centred on the
  // surface there (HandLocator::fromSeedPixel, refined as the automatic locator's centres are; centreBy
  // "seed"), whatever the locator, and the automatic locator follows the hand from it into the next
  // frames. Any thread.
  void seed(int index, int u, int v);
  int analyzedFrames() const { return analyzed_; }
  // 0, or the most frames analyzeBatch() sends to the GPU at once since a larger batch found too little
  // GPU memory (it was then retried in halves).
  int gpuBatchLimit() const { return gpuBatchLimit_; }

 private:
  // Reads and validates frame `index` (result gets its index and name); throws hv::Error naming it.
  void read(int index, FrameResult& result, DepthFrame& frame) const;
  struct FramesRead {
    std::vector<int> indices;
    std::vector<FrameResult> results;  // index and name set
    std::vector<DepthFrame> frames;
    std::vector<std::exception_ptr> failures;  // a frame that could not be read has its exception here
  };
  // read() of every index on several threads.
  FramesRead readAll(const std::vector<int>& indices) const;
  // Centres (ground truth or the locator, following the previous frame) and crops a frame read.
  HandCrop centreAndCrop(FrameResult& result, const DepthFrame& frame);
  // Crop, estimate and finish one frame read; an hv::Error becomes the result's error.
  void estimateOne(FrameResult& result, const DepthFrame& frame, FrameAnalysis* analysis);
  void finish(FrameResult& result, const DepthFrame& frame, const Estimate& estimate);
  void fail(FrameResult& result, const Error& error);

  const Pipeline& pipeline_;
  const RecordingSource& recording_;
  RecordingAnalyzerOptions options_;
  HandLocator locator_;
  std::optional<CentreFile> centres_;              // LocatorMode::File
  std::optional<Eigen::Vector3d> previousCentre_;  // automatic locator: follow the hand
  std::map<int, std::pair<int, int>> seeds_;       // frame -> the pixel the user put on the hand
  mutable std::mutex seedsMutex_;
  int previousIndex_ = -2;
  StageTimings timings_;
  int analyzed_ = 0;
  int gpuBatchLimit_ = 0;
  std::future<FramesRead> prefetch_;  // the next batch's frames, being read
};

}  // namespace hv
