// Every frame's analysis of the open recording, kept for the whole recording whichever path produced it:
// the frame queue, Analyse All, the analysis cache on disk or an opened results file. Frames analysed in
// the studio are kept in memory (AnalysedFrame: ~17 KB a frame, no pixels); the frames of an analysis
// file (the cache, opened .h5 results) stay in the file and are read when asked for, a block around the
// frame asked for at a time, the last few hundred kept. What the timeline, Next Worst and the metrics
// need of every frame is a summary under one selection: each frame's fused joints and error, with the
// ground truth, about 1 KB a frame (doubles: the metrics are the exports' numbers). Workers add frames
// while the GUI thread reads them.
#pragma once

#include "hv/core/Evaluation.h"
#include "hv/io/AnalysedFrame.h"

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace hv {
class AnalysisFileReader;
}

namespace hv::widgets {

class TaskProgress;

class AnalysisStore {
 public:
  AnalysisStore();
  ~AnalysisStore();

  // Forgets every frame; `frames` is the recording's length.
  void reset(int frames);
  int frameCount() const;
  // Keeps `frame` in memory (its index says where); a frame already kept is replaced. Any thread.
  void put(AnalysedFrame frame);
  // Every frame of `file` becomes known, replacing what was kept for it, without being read: its failures
  // and ground truth are read now (and its fused poses and errors when they are of the summary's
  // selection), the rest when a frame is asked for. hv::Error naming the file when it cannot be read.
  void attach(std::shared_ptr<const AnalysisFileReader> file);
  // The kept frame (analysis or failure), read from its file when it is there; null when not kept or
  // when its file cannot be read any more.
  std::shared_ptr<const AnalysedFrame> get(int index) const;
  // The kept analysis or null. For the moment only: a frame read from a file stays valid until a few
  // hundred others have been read; one kept in memory until reset().
  const FrameAnalysis* analysis(int index) const;
  bool has(int index) const;
  int keptCount() const;             // frames with an analysis or a failure
  int fileFrameCount() const;        // of them, the frames that stay in files
  std::vector<int> missing() const;  // frames neither analysed nor failed, in order
  // Every kept frame, in frame order, files read whole: for small stores (tests, a few thousand frames).
  std::vector<std::shared_ptr<const AnalysedFrame>> frames() const;
  // Bumped by every put(), attach() and reset(): readers that summarise the store see whether it changed.
  long revision() const;

  // What the store holds at one moment, for one worker that reads every frame while the store goes on
  // (exports, the cache, re-selection): frames read from files a chunk at a time. Not for two threads.
  class Snapshot {
   public:
    int frameCount() const { return static_cast<int>(memory_.size()); }
    int keptCount() const { return kept_; }
    int joints() const { return joints_; }
    std::shared_ptr<const AnalysedFrame> get(int index) const;

   private:
    friend class AnalysisStore;
    std::vector<std::shared_ptr<const AnalysedFrame>> memory_;
    std::vector<std::shared_ptr<const AnalysisFileReader>> files_;
    std::vector<short> file_;  // per frame: index into files_, -1 where not in a file
    std::vector<int> slot_;
    int kept_ = 0, joints_ = 0;
    mutable int chunkFile_ = -1, chunkFirst_ = 0;
    mutable std::vector<AnalysedFrame> chunk_;
  };
  Snapshot snapshot() const;

  // --- the summary under one selection
  // Per frame: the fused error (mm) under `options`, NaN where there is no analysis or no ground truth.
  // Under another selection than the summary's, a store whose frames are mostly in memory or few is
  // summarised anew at once; a large one gives NaN everywhere until summarise() has run for `options`.
  std::vector<double> frameErrors(const SelectionOptions& options) const;
  // The community's metrics of the kept frames with ground truth under `options`; nothing when none (or,
  // as frameErrors, not summarised yet).
  std::optional<MethodEvaluation> evaluation(const SelectionOptions& options, const std::string& method) const;
  // Per frame: the mean distance (mm) between this store's and `other`'s fused joints under `options`,
  // NaN where either lacks the frame (or is not summarised under `options`, as frameErrors).
  std::vector<double> differences(const AnalysisStore& other, const SelectionOptions& options) const;
  // Whether frameErrors(options) answers without reading the files' frames.
  bool summarised(const SelectionOptions& options) const;
  // Whether summarising anew would read so many frames from files that it belongs in the background.
  bool summaryIsSlow() const;
  // Summarises every frame under `options` (reading the files' frames a chunk at a time; any thread),
  // then makes that the store's summary, with the frames put meanwhile. Stops when `progress` is cancelled.
  void summarise(const SelectionOptions& options, TaskProgress* progress = nullptr);

  static constexpr int kNearFrames = 512;    // full frames read from files kept (~17 KB each)
  static constexpr int kSlowSummary = 3000;  // more frames in files than this: summarise in the background

 private:
  struct Summary;
  std::shared_ptr<const AnalysedFrame> readNear(int index) const;  // mutex held
  void summariseLocked(int index, const AnalysedFrame* frame);     // mutex held
  // The summary under `options` (made now when that is fast), or null; mutex not held.
  std::shared_ptr<Summary> summaryFor(const SelectionOptions& options) const;
  Snapshot snapshotLocked() const;

  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const AnalysedFrame>> memory_;
  // Replaced frames stay alive until reset(), so that a pointer from analysis() never dangles meanwhile.
  std::vector<std::shared_ptr<const AnalysedFrame>> replaced_;
  std::vector<std::shared_ptr<const AnalysisFileReader>> files_;
  std::vector<short> file_;  // per frame: index into files_, -1 where not in a file
  std::vector<int> slot_;
  std::vector<unsigned char> failed_;
  int kept_ = 0, inFiles_ = 0, joints_ = 0;
  long revision_ = 0;
  std::vector<double> truth_;  // per frame joints_ x 3, NaN without ground truth
  // The frames read from files lately, most recent first.
  mutable std::map<int, std::shared_ptr<const AnalysedFrame>> near_;
  mutable std::list<int> nearOrder_;
  mutable std::shared_ptr<Summary> summary_;
  // Frames put while summarise() runs: it summarises them again before it installs its summary.
  std::vector<int> putDuringSummary_;
  int summarising_ = 0;
  long generation_ = 0;  // bumped by reset() and attach(): a summary begun before is of other frames
};

}  // namespace hv::widgets
