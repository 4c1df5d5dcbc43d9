// Analyses every frame of the open recording in the background (cancellable), keeping per frame only
// what re-selection needs (per-view joints and both nets' logits, not the rendered views: ~25 KB a frame),
// so that the timeline's error strip and the metrics follow any change of N, selector or fusion at once.
#pragma once

#include "hv/core/FrameAnalysis.h"
#include "hv/core/Pipeline.h"
#include "hv/core/ViewSelection.h"
#include "hv/io/RecordingSource.h"

#include <QFutureWatcher>
#include <QObject>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace hv::studio {

class RecordingSweep : public QObject {
  Q_OBJECT

 public:
  explicit RecordingSweep(QObject* parent = nullptr);
  ~RecordingSweep() override;

  void start(std::shared_ptr<const Pipeline> pipeline, const RecordingSource* recording);
  void cancel();
  void clear();
  bool running() const { return watcher_.isRunning(); }
  int done() const { return done_; }
  int total() const { return total_; }

  // Per frame: the fused error (mm) under `options`, NaN where there is no analysis or no ground truth.
  std::vector<double> frameErrors(const SelectionOptions& options) const;
  // Mean error per joint and the maximum joint error of each frame, over frames with ground truth.
  std::vector<double> jointErrors(const SelectionOptions& options, std::vector<double>* frameMaxErrors) const;

 signals:
  void progress(int done, int total);
  void finished();

 private:
  struct Frame {
    std::optional<FrameAnalysis> analysis;
    std::optional<Eigen::MatrixX3d> truth;
  };
  std::vector<Frame> frames_;
  QFutureWatcher<void> watcher_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> done_{0};
  int total_ = 0;
};

}  // namespace hv::studio
