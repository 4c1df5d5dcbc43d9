// Everything the networks say about one frame: per-view joints and both confidence nets' logits.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/HandCrop.h"

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

namespace hv {

struct StageTimings {
  double cropMs = 0, renderMs = 0, a2jMs = 0, teacherMs = 0, studentMs = 0, fusionMs = 0;
  // Pipeline::estimateBatch on CUDA: every stage after the crop at once (one graph, no split).
  double batchMs = 0;
  double totalMs() const { return cropMs + renderMs + a2jMs + teacherMs + studentMs + fusionMs + batchMs; }
  StageTimings& operator+=(const StageTimings& o) {
    cropMs += o.cropMs, renderMs += o.renderMs, a2jMs += o.a2jMs, teacherMs += o.teacherMs;
    studentMs += o.studentMs, fusionMs += o.fusionMs, batchMs += o.batchMs;
    return *this;
  }
};

struct ViewJoints {
  Eigen::MatrixX3d uvdCrop;  // J x (crop u, crop v, normalised depth) as A2J predicts them in that view
  Eigen::MatrixX3d xyzMm;    // J x 3 in the original camera (method.md §1.5)
};

struct FrameAnalysis {
  HandCrop crop;
  CameraIntrinsics intrinsics;
  std::vector<std::int32_t> renderedViewsMm;  // 25 x 176 x 176 rendered depth (mm), rig order
  std::vector<ViewJoints> views;              // 25, rig order
  std::vector<double> teacherLogits;          // 25 raw logits of the teacher over all 25 views
  std::vector<double> studentLogits;          // 25 raw logits of the student, empty without one
  // The teacher's logits when it sees only a uniform subset (its attention spans the views it is
  // given): N -> N logits in the subset's order, for N = 1, 3, 9, 15, 25.
  std::map<int, std::vector<double>> uniformTeacherLogits;
  StageTimings timings;
};

}  // namespace hv
