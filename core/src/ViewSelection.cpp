// Selection and fusion of views (method.md §5.3, §6.4).
#include "hv/core/ViewSelection.h"

#include "hv/core/Error.h"
#include "hv/core/VirtualCameraRig.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace hv {

std::string selectorName(Selector s) {
  switch (s) {
    case Selector::Uniform:
      return "uniform";
    case Selector::Teacher:
      return "teacher";
    case Selector::Student:
      return "student";
    case Selector::Random:
      return "random";
  }
  return "student";
}

Selector selectorFromName(const std::string& name) {
  for (Selector s : {Selector::Uniform, Selector::Teacher, Selector::Student, Selector::Random}) {
    if (selectorName(s) == name) return s;
  }
  throw Error("unknown selector '" + name + "' (known: uniform, teacher, student, random)");
}

std::string fusionName(Fusion f) { return f == Fusion::Mean ? "mean" : "confidence"; }

Fusion fusionFromName(const std::string& name) {
  if (name == "confidence") return Fusion::Confidence;
  if (name == "mean") return Fusion::Mean;
  throw Error("unknown fusion '" + name + "' (known: confidence, mean)");
}

void SelectionOptions::validate() const {
  if (views < 1 || views > VirtualCameraRig::kGridViews) {
    throw Error("the number of views must lie in 1..25, not " + std::to_string(views));
  }
  if (selector == Selector::Uniform) VirtualCameraRig::uniformSubset(views);  // throws for other N
}

std::vector<int> topK(const std::vector<double>& values, int k) {
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] > values[b]; });
  order.resize(std::min<size_t>(order.size(), static_cast<size_t>(k)));
  return order;
}

std::vector<double> softmaxOver(const std::vector<double>& values, const std::vector<int>& indices) {
  double top = -INFINITY;
  for (int i : indices) top = std::max(top, values.at(i));
  std::vector<double> w;
  double sum = 0;
  for (int i : indices) {
    w.push_back(std::exp(values.at(i) - top));
    sum += w.back();
  }
  for (double& x : w) x /= sum;
  return w;
}

std::vector<double> fusionWeights(Fusion fusion, int views, const std::vector<double>& selectedLogits) {
  if (fusion == Fusion::Mean) return std::vector<double>(static_cast<size_t>(views), 1.0 / static_cast<double>(views));
  if (selectedLogits.size() != static_cast<size_t>(views)) {
    throw Error("confidence fusion of " + std::to_string(views) + " views needs as many logits, not " +
                std::to_string(selectedLogits.size()));
  }
  std::vector<int> local(selectedLogits.size());
  std::iota(local.begin(), local.end(), 0);
  return softmaxOver(selectedLogits, local);
}

// Zero plus each term in view order: the order the golden outputs were made with.
Eigen::MatrixX3d fuseJoints(const std::vector<Eigen::MatrixX3d>& xyzMm, const std::vector<double>& weights) {
  if (xyzMm.empty() || xyzMm.size() != weights.size()) throw Error("fusion needs one weight per view, and a view");
  Eigen::MatrixX3d fused = Eigen::MatrixX3d::Zero(xyzMm[0].rows(), 3);
  for (size_t k = 0; k < xyzMm.size(); ++k) fused += weights[k] * xyzMm[k];
  return fused;
}

Estimate select(const FrameAnalysis& analysis, const SelectionOptions& options) {
  options.validate();
  if (analysis.views.size() != static_cast<size_t>(VirtualCameraRig::kGridViews) ||
      analysis.teacherLogits.size() != analysis.views.size()) {
    throw Error("the frame analysis does not hold 25 views with teacher logits");
  }
  const int n = options.views;
  Estimate estimate;
  std::vector<double> subsetLogits;  // logits aligned with estimate.views
  switch (options.selector) {
    case Selector::Uniform: {
      estimate.views = VirtualCameraRig::uniformSubset(n);
      const auto it = analysis.uniformTeacherLogits.find(n);
      if (it == analysis.uniformTeacherLogits.end())
        throw Error("the analysis has no teacher logits for uniform-" + std::to_string(n) +
                    " (JSON results written before 2026-12-18 keep the teacher over all 25 views only): choose "
                    "N = 25 or another selector, or write the results again with handview analyze --full");
      subsetLogits = it->second;
      break;
    }
    case Selector::Teacher:
      estimate.views = topK(analysis.teacherLogits, n);
      for (int v : estimate.views) subsetLogits.push_back(analysis.teacherLogits[v]);
      break;
    case Selector::Student:
      if (analysis.studentLogits.size() != analysis.views.size()) {
        throw Error("this model has no student network: use the teacher or uniform selector");
      }
      estimate.views = topK(analysis.studentLogits, n);
      for (int v : estimate.views) subsetLogits.push_back(analysis.studentLogits[v]);
      break;
    case Selector::Random: {
      std::vector<int> all(VirtualCameraRig::kGridViews);
      std::iota(all.begin(), all.end(), 0);
      std::mt19937_64 engine(options.randomSeed);
      std::shuffle(all.begin(), all.end(), engine);
      estimate.views.assign(all.begin(), all.begin() + n);
      for (int v : estimate.views) subsetLogits.push_back(analysis.teacherLogits[v]);
      break;
    }
  }
  estimate.weights = fusionWeights(options.fusion, n, subsetLogits);
  std::vector<Eigen::MatrixX3d> xyzMm;
  for (int v : estimate.views) xyzMm.push_back(analysis.views[v].xyzMm);
  estimate.xyzMm = fuseJoints(xyzMm, estimate.weights);
  return estimate;
}

}  // namespace hv
