// Parity of our LibTorch networks with the official implementation's outputs (tests/data/golden).
#include "SafetensorsFile.h"
#include "TestData.h"
#include "hv/core/ViewSelection.h"
#include "nn/A2J.h"
#include "nn/ModuleWeights.h"
#include "nn/TeacherConfidenceNet.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

using namespace hv;

namespace {

torch::Tensor load(const std::string& fixture, const std::string& name, at::IntArrayRef shape,
                   torch::Dtype dtype = torch::kFloat) {
  const std::string path = test::goldenDir() + "/" + fixture + "/" + name + ".bin";
  if (dtype == torch::kLong) {
    auto raw = test::readRaw<std::int64_t>(path);
    return torch::from_blob(raw.data(), shape, torch::kLong).clone();
  }
  auto raw = test::readRaw<float>(path);
  return torch::from_blob(raw.data(), shape, torch::kFloat).clone();
}

// max |a - b| - rtol * |b| must stay below atol (numpy's allclose).
void expectClose(const torch::Tensor& ours, const torch::Tensor& golden, double atol, double rtol, const char* what) {
  ASSERT_EQ(ours.sizes(), golden.sizes()) << what;
  const torch::Tensor excess = (ours - golden).abs() - rtol * golden.abs();
  const double worst = excess.max().item<double>();
  std::cout << what << ": largest |difference| " << (ours - golden).abs().max().item<double>() << "\n";
  EXPECT_LE(worst, atol) << what;
}

}  // namespace

TEST(A2JGolden, AnchorsFlatteningAndDecoding) {
  const char* f = "a2j_decode";
  const torch::Tensor anchors = load(f, "anchors", {1936, 2});
  EXPECT_TRUE(torch::equal(nn::A2JImpl::makeAnchors(), anchors));
  const torch::Tensor cls = nn::A2JImpl::flattenHead(load(f, "classification_raw", {2, 224, 11, 11}), 14, 1);
  const torch::Tensor reg = nn::A2JImpl::flattenHead(load(f, "regression_raw", {2, 448, 11, 11}), 14, 2);
  const torch::Tensor dep = nn::A2JImpl::flattenHead(load(f, "depth_raw", {2, 224, 11, 11}), 14, 1);
  EXPECT_TRUE(torch::equal(cls, load(f, "classification", {2, 1936, 14})));
  EXPECT_TRUE(torch::equal(reg, load(f, "regression", {2, 1936, 14, 2})));
  EXPECT_TRUE(torch::equal(dep, load(f, "depth", {2, 1936, 14})));
  nn::A2J a2j(14, nn::BackboneKind::ResNet18);
  const nn::A2JOutput out = a2j->decode(cls, reg, dep);
  expectClose(out.anchorJoints, load(f, "anchor_joints_2d", {2, 14, 2}), 1e-3, 0, "anchor joints (px)");
  expectClose(out.joints.slice(-1, 0, 2), load(f, "regression_joints_2d", {2, 14, 2}), 1e-3, 0, "joints (px)");
  expectClose(out.joints.select(-1, 2), load(f, "depth_value", {2, 14}), 1e-5, 0, "depth");
  // The transposed convention: component 0 follows the feature row of each joint's logit peak.
  const torch::Tensor bump = load(f, "bump_rowcol", {2, 14, 2});
  const double nearRowCol = (out.anchorJoints - (16 * bump + 8)).norm(2, -1).max().item<double>();
  EXPECT_LT(nearRowCol, 3.0);
}

// The three A2J heads are one class (A2JHead) with different channel counts; the fixture keeps the
// classification head at its official size, whose weights are float16 (the flattening of all three is
// pinned exactly by the a2j_decode fixture above).
TEST(A2JGolden, HeadWithHalfPrecisionWeights) {
  torch::NoGradGuard noGrad;
  const char* f = "a2j_heads";
  const SafetensorsFile weights = SafetensorsFile::read(test::goldenDir() + "/a2j_heads/weights.safetensors");
  EXPECT_EQ(weights.tensor("a2j.classificationModel.conv1.weight").scalar_type(), torch::kHalf);
  nn::A2JHead classification(1024, 224);
  EXPECT_GT(nn::loadModuleState(*classification, weights, "a2j.classificationModel."), 0);
  classification->eval();
  const torch::Tensor x3 = load(f, "x3", {1, 1024, 11, 11});
  torch::Tensor act1, act4;
  const torch::Tensor cls = nn::A2JImpl::flattenHead(classification->forwardWithActivations(x3, &act1, &act4), 14, 1);
  expectClose(act1, load(f, "cls_act1", {1, 256, 11, 11}), 1e-4, 1e-4, "classification act1");
  expectClose(act4, load(f, "cls_act4", {1, 256, 11, 11}), 2e-4, 1e-3, "classification act4");
  expectClose(cls, load(f, "classification", {1, 1936, 14}), 2e-4, 1e-3, "classification");
}

TEST(TeacherGolden, LogitsSelectionAndFusion) {
  torch::NoGradGuard noGrad;
  const char* f = "teacher_confnet";
  nn::TeacherConfidenceNet teacher;
  nn::loadModuleState(*teacher, SafetensorsFile::read(test::goldenDir() + "/teacher_confnet/weights.safetensors"),
                      "conf_fuse_net.");
  teacher->eval();
  const torch::Tensor cls = load(f, "classification", {1, 25, 1936, 14});
  const torch::Tensor reg = load(f, "regression", {1, 25, 1936, 14, 2});
  const torch::Tensor dep = load(f, "depthregression", {1, 25, 1936, 14});
  const torch::Tensor input = nn::TeacherConfidenceNetImpl::encoderInput(cls, reg, dep).view({1, 25, 14, 64, 11, 11});
  EXPECT_TRUE(torch::equal(input[0][0][0], load(f, "enc_input_view0_joint0", {64, 11, 11})));
  EXPECT_TRUE(torch::equal(input[0][7][9], load(f, "enc_input_view7_joint9", {64, 11, 11})));

  const nn::TeacherOutput out = teacher->forward(cls, reg, dep);
  expectClose(out.encodeOut, load(f, "encode_out", {1, 25, 14, 256}), 1e-4, 1e-4, "encoder");
  expectClose(out.viewFeatures, load(f, "view_features", {1, 25, 256}), 1e-4, 1e-4, "view features");
  expectClose(out.attentionOut, load(f, "attention_out", {1, 25, 256}), 1e-4, 1e-4, "attention");
  expectClose(out.ffnOut, load(f, "ffn_out", {1, 25, 256}), 1e-4, 1e-4, "feed-forward");
  expectClose(out.logits, load(f, "conf_logits", {1, 25}), 1e-4, 1e-4, "logits");

  // Selection and fusion through our select(): a FrameAnalysis holding the fixture's per-view joints.
  const torch::Tensor joints = load(f, "joints_3d", {1, 25, 14, 3}).to(torch::kDouble);
  FrameAnalysis analysis;
  const torch::Tensor logits = out.logits.to(torch::kDouble).contiguous();
  analysis.teacherLogits.assign(logits.data_ptr<double>(), logits.data_ptr<double>() + 25);
  for (int v = 0; v < 25; ++v) {
    ViewJoints view;
    view.xyzMm.resize(14, 3);
    for (int j = 0; j < 14; ++j) {
      for (int c = 0; c < 3; ++c) view.xyzMm(j, c) = joints[0][v][j][c].item<double>();
    }
    analysis.views.push_back(view);
  }
  for (int k : {25, 3}) {
    SelectionOptions options;
    options.selector = Selector::Teacher;
    options.views = k;
    const Estimate e = select(analysis, options);
    const torch::Tensor ids = load(f, "select" + std::to_string(k) + "_ids", {1, k}, torch::kLong);
    const torch::Tensor weights = load(f, "select" + std::to_string(k) + "_weights", {1, k});
    const torch::Tensor fused = load(f, "select" + std::to_string(k) + "_joints", {1, 14, 3});
    for (int i = 0; i < k; ++i) {
      EXPECT_EQ(e.views[i], ids[0][i].item<std::int64_t>());
      EXPECT_NEAR(e.weights[i], weights[0][i].item<double>(), 1e-5);
    }
    double worst = 0;
    for (int j = 0; j < 14; ++j) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(e.xyzMm(j, c) - fused[0][j][c].item<double>()));
    }
    std::cout << "select-" << k << " fused joints: largest difference " << worst << " mm\n";
    EXPECT_LT(worst, 1e-3);
  }
  SelectionOptions mean;
  mean.selector = Selector::Teacher;
  mean.views = 25;
  mean.fusion = Fusion::Mean;
  const Estimate plain = select(analysis, mean);
  const torch::Tensor golden = load(f, "joints_mean", {1, 14, 3});
  for (int j = 0; j < 14; ++j) EXPECT_NEAR(plain.xyzMm(j, 0), golden[0][j][0].item<double>(), 1e-3);
}
