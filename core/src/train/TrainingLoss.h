// Internal to hv_core: the two stages' losses (method.md §5.4, §6.3): L = L_A2J + 0.1 L_J for A2J and the
// teacher, L_light (beta = 100) for the student.
#pragma once

#include "train/TrainingForward.h"

namespace hv {

struct TeacherStageLoss {
  torch::Tensor total, a2j, joint;
};

// A2J's anchor and regression losses against every view's targets, and the joint loss of the teacher's
// top-`selectViews` confidence fusion against the ground truth.
TeacherStageLoss teacherStageLoss(const TrainingForward& forward, const TrainingBatch& batch, int selectViews);
// The student's logits distilled from the frozen teacher's.
torch::Tensor studentStageLoss(const torch::Tensor& studentLogits, const torch::Tensor& teacherLogits);

}  // namespace hv
