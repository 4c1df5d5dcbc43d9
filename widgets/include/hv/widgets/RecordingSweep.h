// Analyse All: every frame of the open recording not yet in the document's AnalysisStore, in the
// background on several workers, each frame kept as it finishes (the timeline and the metrics follow at
// once); cancel stops it with the finished frames kept, and starting again resumes with the rest.
#pragma once

#include "hv/core/Evaluation.h"
#include "hv/core/Pipeline.h"
#include "hv/core/ViewSelection.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"

#include <QObject>
#include <memory>
#include <optional>
#include <vector>

namespace hv::widgets {

class AnalysisStore;
class BackgroundTask;

class RecordingSweep : public QObject {
  Q_OBJECT

 public:
  // Frames go into `store`, which outlives the sweep.
  explicit RecordingSweep(AnalysisStore* store, QObject* parent = nullptr);
  ~RecordingSweep() override;

  // How Analyse All uses `cores` cores: workers side by side, each running LibTorch on `threads` threads,
  // workers x threads at most the cores but one (the GUI thread's), so that nothing is oversubscribed.
  // LibTorch's OpenMP threads are per calling thread: each worker sets its own (Pipeline::setCpuThreads).
  struct Plan {
    int workers = 1, threads = 1;
  };
  static Plan plan(int cores);
  // Analyses the frames the store lacks with `options` (the frame queue's, so that both give the same
  // numbers) on `workers` analyzers side by side (0: plan()'s for this machine).
  void start(std::shared_ptr<const Pipeline> pipeline, std::shared_ptr<const RecordingSource> recording,
             const RecordingAnalyzerOptions& options = {}, int workers = 0);
  void cancel();
  // Stops the work (waiting for it); the store keeps what it has.
  void clear();
  bool running() const;
  int done() const;   // frames kept (analysed or failed), this run's and earlier ones
  int total() const;  // the recording's frames once any is kept or a run started, else 0
  int workers() const { return workers_; }
  int threadsPerWorker() const { return threads_; }

  // Per frame: the fused error (mm) under `options`, NaN where there is no analysis or no ground truth.
  std::vector<double> frameErrors(const SelectionOptions& options) const;
  // The community's metrics (hv::Evaluation) of the frames with ground truth under `options`; nothing
  // when no analysed frame has ground truth.
  std::optional<MethodEvaluation> evaluation(const SelectionOptions& options) const;

 signals:
  void progress(int done, int total);
  void finished();

 private:
  AnalysisStore* store_;
  BackgroundTask* task_ = nullptr;
  bool started_ = false;
  int workers_ = 0, threads_ = 1;
};

}  // namespace hv::widgets
