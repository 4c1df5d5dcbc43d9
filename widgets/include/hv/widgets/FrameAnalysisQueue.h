// Analyses frames of the open recording off the GUI thread, one at a time, the newest request winning,
// through the same RecordingAnalyzer as `handview analyze`. Every analysis goes into the document's
// AnalysisStore, kept for the whole recording; a frame already there is never analysed again: its views
// are re-rendered from its kept crop (a few milliseconds) and it is ready at once.
#pragma once

#include "hv/core/FrameAnalysis.h"
#include "hv/core/Pipeline.h"
#include "hv/io/AnalysedFrame.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <algorithm>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <set>

namespace hv::widgets {

class AnalysisStore;

class FrameAnalysisQueue : public QObject {
  Q_OBJECT

 public:
  // Analyses go into `store`, which outlives the queue.
  explicit FrameAnalysisQueue(AnalysisStore* store, QObject* parent = nullptr);
  ~FrameAnalysisQueue() override;

  // What the analyses run on; forgets the rendered views it holds (the store is its owner's to reset).
  // Null: nothing to analyse.
  void reset(std::shared_ptr<const Pipeline> pipeline, std::shared_ptr<const RecordingSource> recording);
  // Frame `index`: analysisReady(index) at once when it is kept (`frame`, when given, is that frame as
  // read, so that it is not read again), else once the worker has it.
  void request(int index, const DepthFrame* frame = nullptr);
  // Frame `index` read and, as it is kept, its views drawn again on a worker: the frame playback shows
  // next, ready when it is asked for. Nothing for a frame not kept (its analysis is request()'s to start)
  // or while another is being prepared.
  void prepare(int index);
  // The frame prepare(index) read, its views then kept as if shown (request() finds them); waits for a
  // prepare under way. Nothing when this frame was not prepared or could not be read.
  std::optional<DepthFrame> takePrepared(int index);
  // The analysis with its rendered views for the frames last shown, else the kept numbers, else null.
  const FrameAnalysis* analysis(int index) const;
  QString failure(int index) const;  // why frame `index` has no analysis, or empty
  // The user put pixel (u, v) of frame `index` (`frame`, when given) on the hand: the frame is analysed
  // again centred there (RecordingAnalyzer::seed), and the frames after it that the automatic locator
  // had followed from the old centre again when next asked for.
  void reseed(int index, int u, int v, const DepthFrame* frame = nullptr);
  bool seeded(int index) const { return seeded_.count(index) > 0; }
  bool busy() const { return watcher_.isRunning(); }
  int running() const { return busy() ? running_ : -1; }  // the frame the worker analyses, or -1
  const RecordingAnalyzerOptions& options() const { return options_; }
  // The options the next reset() analyses with (by default the command line's).
  void setOptions(const RecordingAnalyzerOptions& options) { chosen_ = options; }
  // LibTorch's threads for the next analyses (the worker sets its own: OpenMP's are per thread); fewer
  // while Analyse All has the other cores.
  void setCpuThreads(int threads) { threads_ = std::max(1, threads); }

  static constexpr int kRenderedFrames = 4;  // ~3.4 MB each (the 25 rendered views)

 signals:
  void analysisReady(int index);
  void analysisFailed(int index, const QString& message);
  void busyChanged(bool busy);

 private:
  struct Outcome {
    std::shared_ptr<FrameAnalysis> analysis;
    AnalysedFrame kept;
  };
  struct Prepared {
    std::optional<DepthFrame> frame;
    std::shared_ptr<FrameAnalysis> analysis;    // its views drawn; null when they could not be
    std::shared_ptr<const AnalysedFrame> kept;  // what they were drawn from
  };
  void start(int index);
  void finished();
  void remember(int index, std::shared_ptr<FrameAnalysis> analysis);

  AnalysisStore* store_;
  std::shared_ptr<const Pipeline> pipeline_;
  std::shared_ptr<const RecordingSource> recording_;
  std::shared_ptr<RecordingAnalyzer> analyzer_;  // used by one worker at a time
  RecordingAnalyzerOptions options_;
  RecordingAnalyzerOptions chosen_;
  QFutureWatcher<Outcome> watcher_;
  int running_ = -1;
  std::optional<int> pending_;
  std::map<int, std::shared_ptr<FrameAnalysis>> rendered_;
  std::set<int> stale_;    // kept frames to analyse again (re-seeded, or tracked from an old seed)
  std::set<int> seeded_;   // frames the user re-seeded
  std::list<int> recent_;  // most recent first
  QFuture<Prepared> prepared_;
  int preparedIndex_ = -1, preparedGeneration_ = 0;
  int generation_ = 0, runningGeneration_ = 0;
  int threads_ = 1;
};

}  // namespace hv::widgets
