// The trainer's forward pass through A2J, the teacher and the student.
#include "train/TrainingForward.h"

#include "AutocastScope.h"
#include "ViewBatchRenderer.h"

#include <torch/torch.h>

namespace hv {

namespace {
constexpr int kViews = VirtualCameraRig::kGridViews;
}

TrainingForward forwardViews(nn::ModelNetworks& nets, const TrainingBatch& b, bool autocast) {
  TrainingForward out;
  const torch::Tensor views = ViewBatchRenderer::render(b.crops, b.renderParams).to(torch::kFloat);  // (B, V, H, W)
  const torch::Tensor input = batch::normalisedViews(views, b.geometry);
  const std::int64_t j = nets.a2j->jointCount();
  {
    AutocastScope scope(autocast, torch::kBFloat16);
    out.heads = nets.a2j->forward(input);
    out.logits = nets.teacher
                     ->forward(out.heads.classification.view({b.frames, kViews, -1, j}),
                               out.heads.regression.view({b.frames, kViews, -1, j, 2}),
                               out.heads.depth.view({b.frames, kViews, -1, j}))
                     .logits.to(torch::kFloat);
  }
  out.joints = out.heads.joints.to(torch::kFloat).view({b.frames, kViews, j, 3});
  out.xyz = batch::cropToOriginal(out.joints, b.geometry);
  return out;
}

torch::Tensor studentLogits(nn::ModelNetworks& nets, const torch::Tensor& crops, bool autocast) {
  AutocastScope scope(autocast, torch::kBFloat16);
  return nets.student->forwardCrops(crops).to(torch::kFloat);
}

}  // namespace hv
