// The community's evaluation protocol (docs/method.md §8): joint errors, per-joint means and
// the max-frame success curve, for any number of methods against one ground truth.
#pragma once

#include "hv/core/CameraIntrinsics.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hv {

struct MethodEvaluation {
  std::string name;
  int frames = 0;
  double meanErrorMm = 0;                // mean over frames and joints
  std::vector<double> perJointErrorMm;   // mean over frames, per joint
  std::vector<double> frameMaxErrorMm;   // max over joints, per frame
  std::vector<double> frameMeanErrorMm;  // mean over joints, per frame
  // Fraction of frames whose max joint error is <= t mm, for t = 0, 1, ..., maxThresholdMm.
  std::vector<double> successCurve;
  double successRate(double thresholdMm) const;  // the same fraction for any threshold
};

class Evaluation {
 public:
  // The toolkit's cameras for UVD -> XYZ: NYU (588.03, -587.07, 320, 240), ICVL (240.99, 240.96, 160, 120),
  // MSRA (241.42, 241.42, 160, 120); other datasets use their camera preset.
  static CameraIntrinsics toolkitIntrinsics(Dataset dataset);

  // Both are frames x (J x 3) joints in XYZ mm; throws hv::Error when the frame or joint counts differ.
  static MethodEvaluation evaluate(const std::string& name, const std::vector<Eigen::MatrixX3d>& groundTruthXyz,
                                   const std::vector<Eigen::MatrixX3d>& predictionXyz, int maxThresholdMm = 84);
  // UVD (pixels, depth mm) to XYZ with the given camera, for whole files.
  static std::vector<Eigen::MatrixX3d> toXyz(const std::vector<Eigen::MatrixX3d>& uvd, const CameraIntrinsics& camera);
};

}  // namespace hv
