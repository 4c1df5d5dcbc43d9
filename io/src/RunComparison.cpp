// Comparing two runs' fused poses frame by frame.
#include "hv/io/RunComparison.h"

#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace hv {

FrameResults readResultsFile(const std::string& path, bool full) {
  if (AnalysisFileReader::isHdf5(path)) return resultsOf(AnalysisFileReader(path), full);
  return FrameResults::readJson(path);
}

namespace {
bool sameCamera(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  auto near = [](double x, double y) { return std::abs(x - y) <= 1e-6 * std::max(1.0, std::abs(x)); };
  return near(a.fx, b.fx) && near(a.fy, b.fy) && near(a.u0, b.u0) && near(a.v0, b.v0) && a.width == b.width &&
         a.height == b.height;
}
}  // namespace

RunComparison RunComparison::of(const FrameResults& a, const FrameResults& b, const std::string& nameA,
                                const std::string& nameB) {
  if (a.recording != b.recording)
    throw Error(nameB + ": is of recording '" + b.recording + "', " + nameA + " of '" + a.recording + "'");
  if (a.jointLayout != b.jointLayout)
    throw Error(nameB + ": has joint layout " + b.jointLayout + ", " + nameA + " " + a.jointLayout);
  if (!sameCamera(a.camera, b.camera)) throw Error(nameB + ": was made with another camera than " + nameA);
  std::map<int, const FrameResult*> inB;
  for (const FrameResult& f : b.frames) {
    if (f.ok()) inB[f.frame] = &f;
  }
  RunComparison c;
  std::vector<double> jointSum;
  int matched = 0;
  for (const FrameResult& fa : a.frames) {
    if (!fa.ok()) continue;
    const auto it = inB.find(fa.frame);
    if (it == inB.end()) {
      ++c.onlyA;
      continue;
    }
    const FrameResult& fb = *it->second;
    inB.erase(it);
    if (fa.xyzMm.rows() != fb.xyzMm.rows())
      throw Error(nameB + ": frame " + std::to_string(fa.frame) + " has another number of joints than in " + nameA);
    const Eigen::VectorXd distance = (fa.xyzMm - fb.xyzMm).rowwise().norm();
    Frame f;
    f.frame = fa.frame;
    f.name = fa.name;
    f.differenceMm = distance.mean();
    Eigen::Index worst = 0;
    f.worstJointMm = distance.maxCoeff(&worst);
    f.worstJoint = static_cast<int>(worst);
    f.errorAMm = fa.errorMm;
    f.errorBMm = fb.errorMm;
    if (jointSum.empty()) jointSum.assign(static_cast<size_t>(distance.size()), 0.0);
    for (Eigen::Index j = 0; j < distance.size(); ++j) jointSum[static_cast<size_t>(j)] += distance[j];
    ++matched;
    c.frames.push_back(std::move(f));
  }
  c.onlyB = static_cast<int>(inB.size());
  for (double s : jointSum) c.jointDifferenceMm.push_back(s / matched);
  double sum = 0, errorA = 0, errorB = 0;
  int errors = 0;
  for (const Frame& f : c.frames) {
    sum += f.differenceMm;
    if (f.errorAMm && f.errorBMm) errorA += *f.errorAMm, errorB += *f.errorBMm, ++errors;
  }
  c.meanDifferenceMm = matched ? sum / matched : std::numeric_limits<double>::quiet_NaN();
  if (errors) c.meanErrorAMm = errorA / errors, c.meanErrorBMm = errorB / errors;
  return c;
}

std::vector<size_t> RunComparison::largest(size_t count) const {
  std::vector<size_t> order(frames.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return frames[x].differenceMm > frames[y].differenceMm; });
  order.resize(std::min(count, order.size()));
  return order;
}

std::vector<int> RunComparison::jointsByDifference() const {
  std::vector<int> order(jointDifferenceMm.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return jointDifferenceMm[static_cast<size_t>(x)] > jointDifferenceMm[static_cast<size_t>(y)];
  });
  return order;
}

}  // namespace hv
