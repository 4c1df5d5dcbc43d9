// The trainer's losses.
#include "train/TrainingLoss.h"

#include "TensorFusion.h"

#include <torch/torch.h>

namespace hv {

TeacherStageLoss teacherStageLoss(const TrainingForward& fw, const TrainingBatch& b, int selectViews) {
  constexpr int kViews = VirtualCameraRig::kGridViews;
  const torch::Tensor targets = batch::originalToCrop(b.gtXyz, b.geometry);  // (B, V, J, 3)
  const torch::Tensor targetUv = targets.slice(-1, 0, 2);
  const torch::Tensor anchorJoints = fw.heads.anchorJoints.to(torch::kFloat).view({b.frames, kViews, -1, 2});
  const torch::Tensor lossAnchor = torch::smooth_l1_loss(anchorJoints, targetUv);
  const torch::Tensor lossReg = 0.5 * torch::smooth_l1_loss(fw.joints.slice(-1, 0, 2), targetUv) +
                                torch::smooth_l1_loss(fw.joints.select(-1, 2), targets.select(-1, 2));
  TeacherStageLoss loss;
  loss.a2j = lossAnchor + 3 * lossReg;
  loss.joint = torch::smooth_l1_loss(batch::fuseTopK(fw.logits, fw.xyz, selectViews), b.gtXyz);
  loss.total = loss.a2j + 0.1 * loss.joint;
  return loss;
}

torch::Tensor studentStageLoss(const torch::Tensor& studentLogits, const torch::Tensor& teacherLogits) {
  return torch::smooth_l1_loss(100 * studentLogits, 100 * teacherLogits);
}

}  // namespace hv
