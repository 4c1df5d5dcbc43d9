// Analyses every frame of the open recording in the background (cancellable), keeping per frame only
// what re-selection needs (per-view joints and both nets' logits, not the rendered views: ~25 KB a frame),
// so that the timeline's error strip and the metrics follow any change of N, selector or fusion at once.
#pragma once

#include "hv/core/Evaluation.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/Pipeline.h"
#include "hv/io/RecordingSource.h"
#include "hv/core/ViewSelection.h"

#include <QObject>
#include <memory>
#include <optional>
#include <vector>

namespace hv::widgets {

class BackgroundTask;

class RecordingSweep : public QObject {
  Q_OBJECT

 public:
  explicit RecordingSweep(QObject* parent = nullptr);
  ~RecordingSweep() override;

  void start(std::shared_ptr<const Pipeline> pipeline, std::shared_ptr<const RecordingSource> recording);
  void cancel();
  void clear();
  bool running() const;
  int done() const;
  int total() const { return total_; }

  // Per frame: the fused error (mm) under `options`, NaN where there is no analysis or no ground truth.
  std::vector<double> frameErrors(const SelectionOptions& options) const;
  // The community's metrics (hv::Evaluation) of the frames with ground truth under `options`; nothing
  // while running or when no analysed frame has ground truth.
  std::optional<MethodEvaluation> evaluation(const SelectionOptions& options) const;

 signals:
  void progress(int done, int total);
  void finished();

 private:
  struct Frame {
    std::optional<FrameAnalysis> analysis;
    std::optional<Eigen::MatrixX3d> truth;
  };
  std::vector<Frame> frames_;  // written by the task's worker while it runs
  BackgroundTask* task_ = nullptr;
  int total_ = 0;
};

}  // namespace hv::widgets
