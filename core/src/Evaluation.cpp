// Joint-error metrics exactly as the evaluation toolkit computes them.
#include "hv/core/Evaluation.h"

#include "hv/core/Error.h"

#include <algorithm>

namespace hv {

CameraIntrinsics Evaluation::toolkitIntrinsics(Dataset dataset) {
  CameraIntrinsics K = CameraIntrinsics::preset(dataset);
  switch (dataset) {
    case Dataset::Nyu:
      K.fy = -587.07;
      break;  // y up, as NYU's own joints; errors do not change
    case Dataset::Icvl:
      K.fx = 240.99, K.fy = 240.96;
      break;
    case Dataset::Msra:
      K.fx = K.fy = 241.42;
      break;
    default:
      break;
  }
  return K;
}

std::vector<Eigen::MatrixX3d> Evaluation::toXyz(const std::vector<Eigen::MatrixX3d>& uvd, const CameraIntrinsics& K) {
  std::vector<Eigen::MatrixX3d> xyz(uvd.size());
  for (size_t i = 0; i < uvd.size(); ++i) {
    xyz[i].resize(uvd[i].rows(), 3);
    for (Eigen::Index j = 0; j < uvd[i].rows(); ++j) xyz[i].row(j) = K.uvdToXyz(uvd[i].row(j).transpose()).transpose();
  }
  return xyz;
}

MethodEvaluation Evaluation::evaluate(const std::string& name, const std::vector<Eigen::MatrixX3d>& gt,
                                      const std::vector<Eigen::MatrixX3d>& pred, int maxThresholdMm) {
  if (gt.empty()) throw Error(name + ": the ground truth holds no frames");
  if (gt.size() != pred.size()) {
    throw Error(name + ": " + std::to_string(pred.size()) + " predicted frames for " + std::to_string(gt.size()) +
                " ground-truth frames");
  }
  const Eigen::Index joints = gt[0].rows();
  MethodEvaluation e;
  e.name = name;
  e.frames = static_cast<int>(gt.size());
  e.perJointErrorMm.assign(static_cast<size_t>(joints), 0.0);
  double total = 0;
  for (size_t i = 0; i < gt.size(); ++i) {
    if (gt[i].rows() != joints || pred[i].rows() != joints) {
      throw Error(name + ": frame " + std::to_string(i + 1) + " has " + std::to_string(pred[i].rows()) +
                  " joints, the ground truth " + std::to_string(gt[i].rows()) + " (expected " + std::to_string(joints) +
                  ")");
    }
    const Eigen::VectorXd errors = (pred[i] - gt[i]).rowwise().norm();
    for (Eigen::Index j = 0; j < joints; ++j) e.perJointErrorMm[j] += errors[j];
    e.frameMaxErrorMm.push_back(errors.maxCoeff());
    e.frameMeanErrorMm.push_back(errors.mean());
    total += errors.sum();
  }
  for (double& j : e.perJointErrorMm) j /= e.frames;
  e.meanErrorMm = total / (static_cast<double>(e.frames) * joints);
  for (int t = 0; t <= maxThresholdMm; ++t) e.successCurve.push_back(e.successRate(t));
  return e;
}

double MethodEvaluation::successRate(double thresholdMm) const {
  if (frameMaxErrorMm.empty()) return 0;
  const auto count = std::count_if(frameMaxErrorMm.begin(), frameMaxErrorMm.end(),
                                   [&](double e) { return e <= thresholdMm; });  // inclusive, as the toolkit
  return static_cast<double>(count) / static_cast<double>(frameMaxErrorMm.size());
}

}  // namespace hv
