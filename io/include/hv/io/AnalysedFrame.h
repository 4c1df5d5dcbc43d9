// One frame's analysis kept as numbers (per-view joints, both networks' logits, the crop's centre and
// cube, no rendered views and no crop pixels): what the studio keeps for every frame, its cache and the
// large-run results file hold, and from which results, errors and the rendered views follow again.
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/ViewSelection.h"
#include "hv/io/CropOutlierFilter.h"
#include "hv/io/FrameResultsFile.h"

#include <Eigen/Core>
#include <optional>
#include <string>

namespace hv {

struct AnalysedFrame {
  int frame = 0;
  std::string name;
  std::string error;                           // why the frame has no analysis; empty when it has one
  FrameAnalysis analysis;                      // renderedViewsMm and crop.depthMm empty
  std::optional<Eigen::MatrixX3d> truthXyzMm;  // ground truth in the model's joint layout
  bool ok() const { return error.empty(); }

  // Keeps `analysis` without its pixels (they follow again from the frame: rerender()).
  static AnalysedFrame keep(int frame, std::string name, FrameAnalysis analysis,
                            std::optional<Eigen::MatrixX3d> truthXyzMm);
  static AnalysedFrame failed(int frame, std::string name, std::string error);
  // A frame of `handview analyze --full` JSON output (its logits and per-view joints; the crop around its
  // centre with `cubeMm`). Without the teacher's subset logits (files written before 2026-12-18), uniform
  // selection of fewer than 25 views is not offered for it.
  // hv::Error when the result holds no full analysis.
  static AnalysedFrame fromResult(const FrameResult& result, const CameraIntrinsics& camera,
                                  const Eigen::Vector3d& cubeMm, std::optional<Eigen::MatrixX3d> truthXyzMm);

  // The result `RecordingAnalyzer::analyze` gives for this frame under `selection` (with `full`: the
  // logits and per-view joints too). Throws hv::Error when the selection cannot follow the analysis.
  FrameResult result(const SelectionOptions& selection, bool full) const;
  // The teacher's logits over the uniform subsets of fewer than 25 views (a result's
  // uniformTeacherLogits: the 25-view ones are its teacherLogits).
  static std::map<int, std::vector<double>> uniformBelow25(const FrameAnalysis& analysis);
  // The fused error (mm) under `selection`, or nothing without ground truth, analysis or a valid selection.
  std::optional<double> errorMm(const SelectionOptions& selection) const;

  // The whole analysis again, pixels included: the crop cut from `frame` around the kept centre with the
  // kept cube (and `prefilter`, as the analysis ran), its 25 views rendered as Pipeline::analyze renders
  // them, and each view's crop-space joints where they were not kept. hv::Error when the hand is not there.
  FrameAnalysis rerender(const DepthFrame& frame, const CropOutlierFilterOptions& prefilter = {}) const;
};

}  // namespace hv
