// How alike the teacher's and the student's choices of views are for one frame at one N: the views they
// share, the rank correlation of their 25 confidences and both fused poses.
#pragma once

#include "hv/core/FrameAnalysis.h"
#include "hv/core/ViewSelection.h"

#include <optional>
#include <vector>

namespace hv {

struct TeacherStudentComparison {
  Estimate teacher, student;   // `options` with the selector set to each network
  int sharedViews = 0;         // views both pick
  double rankCorrelation = 0;  // Spearman's, of the two networks' logits over all 25 views

  // Nothing when the analysis has no student logits. Throws what select() throws for bad options.
  static std::optional<TeacherStudentComparison> of(const FrameAnalysis& analysis, const SelectionOptions& options);
  // Spearman's rank correlation of two equally long score lists (real-valued logits: no ties); 0 below two.
  static double spearman(const std::vector<double>& a, const std::vector<double>& b);
};

}  // namespace hv
