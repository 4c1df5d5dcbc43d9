// Choosing N of the 25 views and fusing their joints: a cheap pure function of a FrameAnalysis.
#pragma once

#include "hv/core/FrameAnalysis.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hv {

// uniform = the paper's UNIFORM-N, teacher = SELECT-N, student = LIGHT-N, random = seeded random N.
enum class Selector { Uniform, Teacher, Student, Random };
// confidence = softmax over the selected views' logits; mean = the paper's w/o-confidence ablation.
enum class Fusion { Confidence, Mean };

std::string selectorName(Selector s);
Selector selectorFromName(const std::string& name);
std::string fusionName(Fusion f);
Fusion fusionFromName(const std::string& name);

struct SelectionOptions {
  Selector selector = Selector::Student;
  int views = 3;  // N in 1..25 (uniform: 1, 3, 9, 15 or 25)
  Fusion fusion = Fusion::Confidence;
  std::uint64_t randomSeed = 0;
  // Throws hv::Error with the reason when the combination is invalid.
  void validate() const;
};

struct Estimate {
  std::vector<int> views;       // selected views, highest confidence first (uniform: subset order)
  std::vector<double> weights;  // fusion weights, summing to 1
  Eigen::MatrixX3d xyzMm;       // fused joints, original camera
};

// SELECT/LIGHT: top-N of the teacher's / student's 25 logits; UNIFORM: the uniform subset weighted by the
// teacher's logits over that subset; random: N views drawn from the seed, weighted by the teacher's 25-view
// logits. Throws hv::Error when the analysis lacks what the selector needs (no student).
Estimate select(const FrameAnalysis& analysis, const SelectionOptions& options);

// Indices of the k largest values, largest first (ties: lower index first).
std::vector<int> topK(const std::vector<double>& values, int k);
// Softmax of values[indices[i]] over the given indices only.
std::vector<double> softmaxOver(const std::vector<double>& values, const std::vector<int>& indices);

// The fusion of method.md §6.4, the one host implementation (the batched GPU path runs its tensor twin):
// the weights of `views` selected views, a softmax over their logits (confidence; `selectedLogits` aligned
// with the views) or 1/N each (mean; the logits are not read and may be empty).
std::vector<double> fusionWeights(Fusion fusion, int views, const std::vector<double>& selectedLogits);
// The selected views' joints (original camera) weighted by `weights` and summed.
Eigen::MatrixX3d fuseJoints(const std::vector<Eigen::MatrixX3d>& xyzMm, const std::vector<double>& weights);

}  // namespace hv
