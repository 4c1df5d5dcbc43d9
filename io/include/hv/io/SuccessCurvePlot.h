// A PNG plot of success-frame curves (fraction of frames with max joint error <= t) for several methods.
#pragma once

#include "hv/core/Evaluation.h"

#include <string>
#include <vector>

namespace hv {

class SuccessCurvePlot {
 public:
  // 0..80 mm on x, 0..100 % on y, one coloured line and legend entry per method.
  static void write(const std::string& path, const std::vector<MethodEvaluation>& methods);
};

}  // namespace hv
