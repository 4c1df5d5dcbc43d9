// Every frame's analysis of the open recording, kept as numbers for the whole recording (AnalysedFrame:
// ~25 KB a frame, no pixels), whichever path produced it: the frame queue, Analyse All, the analysis
// cache on disk or an opened results file. Workers add frames while the GUI thread reads them.
#pragma once

#include "hv/core/Evaluation.h"
#include "hv/io/AnalysedFrame.h"

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace hv::widgets {

class AnalysisStore {
 public:
  // Forgets every frame; `frames` is the recording's length.
  void reset(int frames);
  int frameCount() const;
  // Keeps `frame` (its index says where); a frame already kept is replaced. Any thread.
  void put(AnalysedFrame frame);
  // The kept frame (analysis or failure), or null. The pointer stays valid until reset().
  const AnalysedFrame* get(int index) const;
  const FrameAnalysis* analysis(int index) const;  // null unless the frame was analysed
  bool has(int index) const { return get(index) != nullptr; }
  int keptCount() const;             // frames with an analysis or a failure
  std::vector<int> missing() const;  // frames neither analysed nor failed, in order
  // Every kept frame, in frame order.
  std::vector<std::shared_ptr<const AnalysedFrame>> frames() const;
  // Bumped by every put() and reset(): readers that summarise the store see whether it changed.
  long revision() const;

  // Per frame: the fused error (mm) under `options`, NaN where there is no analysis or no ground truth.
  std::vector<double> frameErrors(const SelectionOptions& options) const;
  // The community's metrics of the kept frames with ground truth under `options`; nothing when none.
  std::optional<MethodEvaluation> evaluation(const SelectionOptions& options, const std::string& method) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const AnalysedFrame>> frames_;
  // Replaced frames stay alive until reset(), so that a pointer from get() never dangles meanwhile.
  std::vector<std::shared_ptr<const AnalysedFrame>> replaced_;
  int kept_ = 0;
  long revision_ = 0;
  // The last frameErrors(): scrubbing and Next Worst ask again and again with the same options.
  mutable std::optional<SelectionOptions> errorsOptions_;
  mutable long errorsRevision_ = -1;
  mutable std::vector<double> errors_;
};

}  // namespace hv::widgets
