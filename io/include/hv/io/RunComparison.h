// Two runs over one recording side by side (our model against another, fp16 against fp32, before and
// after fine-tuning): per frame and per joint, how far apart their fused poses are. `handview compare`
// prints it; the studio's timeline and Next Biggest Disagreement use the same numbers.
#pragma once

#include "hv/io/FrameResultsFile.h"

#include <optional>
#include <string>
#include <vector>

namespace hv {

// Results from a .json (handview-results) or .h5 (analysis file) by content; hv::Error naming the file.
FrameResults readResultsFile(const std::string& path, bool full = false);

struct RunComparison {
  struct Frame {
    int frame = 0;
    std::string name;
    double differenceMm = 0;  // mean over joints of the distance between the two fused joints
    int worstJoint = 0;       // the joint the runs disagree on most in this frame
    double worstJointMm = 0;
    std::optional<double> errorAMm, errorBMm;
  };
  std::vector<Frame> frames;                         // frames both runs estimated, in frame order
  std::vector<double> jointDifferenceMm;             // per joint, mean over those frames
  double meanDifferenceMm = 0;                       // NaN without common frames
  int onlyA = 0, onlyB = 0;                          // frames only one run estimated
  std::optional<double> meanErrorAMm, meanErrorBMm;  // over the common frames with ground truth

  // Throws hv::Error naming the file when the runs are of different recordings, joint layouts or cameras.
  static RunComparison of(const FrameResults& a, const FrameResults& b, const std::string& nameA,
                          const std::string& nameB);
  // Indices into frames, largest difference first (ties: lower frame first), at most `count`.
  std::vector<size_t> largest(size_t count) const;
  // Joint indices, largest mean difference first.
  std::vector<int> jointsByDifference() const;
};

}  // namespace hv
