// Another method's UVD result file scored against a recording's ground truth with the community's
// protocol (hv::Evaluation), so that it can stand beside our results on a success curve.
#pragma once

#include "hv/core/Evaluation.h"
#include "hv/io/RecordingSource.h"

#include <string>

namespace hv {

class UvdResultScoring {
 public:
  // `path` holds one line per frame of `recording` in its camera's UVD; every frame must have ground truth
  // with as many joints. The evaluation is named after the file (without folder and extension). Throws
  // hv::Error naming the file (or the recording's frame) on any mismatch. Reads every frame: not for the GUI thread.
  static MethodEvaluation score(const std::string& path, const RecordingSource& recording);
};

}  // namespace hv
