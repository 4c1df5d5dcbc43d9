// The folded inference copies (batch norm folded into each convolution) against the modules they copy,
// in eval mode, with batch-norm statistics far from the identity so that a wrong fold shows.
#include "nn/A2J.h"
#include "nn/AnchorDecode.h"
#include "nn/FoldedA2J.h"
#include "nn/FoldedResNet.h"
#include "nn/StemMaxPool.h"
#include "nn/TeacherConfidenceNet.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <vector>

using namespace hv;

namespace {

// Running statistics and affine parameters as a trained network has them, not the identity.
void perturbBatchNorms(torch::nn::Module& net) {
  torch::NoGradGuard noGrad;
  for (const auto& m : net.modules()) {
    auto* bn = dynamic_cast<torch::nn::BatchNorm2dImpl*>(m.get());
    if (!bn) continue;
    const std::int64_t c = bn->running_mean.size(0);
    bn->running_mean.copy_(torch::randn({c}) * 0.3);
    bn->running_var.copy_(torch::rand({c}) * 2 + 0.2);
    bn->weight.copy_(torch::rand({c}) + 0.5);
    bn->bias.copy_(torch::randn({c}) * 0.2);
  }
  net.eval();
}

double relativeError(const torch::Tensor& ours, const torch::Tensor& reference) {
  return ((ours.to(torch::kFloat) - reference).abs().max() / reference.abs().max()).item<double>();
}

}  // namespace

TEST(FoldedNetworks, BottleneckResNetMatchesItsModules) {
  torch::manual_seed(3);
  nn::ResNet net(nn::BackboneKind::ResNet50);
  net->eval();
  const nn::FoldedResNet before(*net, torch::kFloat, c10::MemoryFormat::Contiguous);  // identity batch norms
  perturbBatchNorms(*net);
  const torch::Tensor x = torch::randn({2, 3, 64, 64});
  torch::NoGradGuard noGrad;
  const nn::ResNetFeatures reference = net->forward(x);
  const nn::FoldedResNet folded(*net, torch::kFloat, c10::MemoryFormat::Contiguous);
  const nn::ResNetFeatures ours = folded.forward(x);
  EXPECT_LT(relativeError(ours.x3, reference.x3), 1e-4);
  EXPECT_LT(relativeError(ours.x4, reference.x4), 1e-4);
  EXPECT_LT(relativeError(folded.classify(ours.x4), net->classify(reference.x4)), 1e-4);
  // A snapshot: the copy made before the statistics changed still computes the old network, which the
  // perturbation moved far (so the agreement above is the fold's, not the batch norms' doing nothing).
  EXPECT_GT(relativeError(before.forward(x).x4, reference.x4), 0.1);
}

TEST(FoldedNetworks, A2JMatchesItsModulesInEvalMode) {
  torch::manual_seed(4);
  nn::A2J a2j(14, nn::BackboneKind::ResNet18Tiny);
  perturbBatchNorms(*a2j);
  const torch::Tensor x = torch::rand({2, 3, 176, 176}) * 2 - 1;
  torch::NoGradGuard noGrad;
  const nn::A2JOutput reference = a2j->forward(x);
  const torch::Tensor referenceMaps = nn::TeacherConfidenceNetImpl::encoderInput(
      reference.classification.unsqueeze(1), reference.regression.unsqueeze(1), reference.depth.unsqueeze(1));
  for (const auto format : {c10::MemoryFormat::Contiguous, c10::MemoryFormat::ChannelsLast}) {
    const nn::FoldedA2J folded(*a2j, torch::kFloat, format);
    const nn::DecodedHeads ours = folded.forward(x, true);
    EXPECT_LT(relativeError(ours.teacherMaps, referenceMaps), 1e-4);
    EXPECT_LT((ours.joints - reference.joints).abs().max().item<double>(), 1e-3);  // crop pixels
    EXPECT_LT((ours.anchorJoints - reference.anchorJoints).abs().max().item<double>(), 1e-3);
    EXPECT_FALSE(folded.forward(x, false).teacherMaps.defined());
  }
}

// Our CUDA decoding of the heads against LibTorch's (A2JImpl::decode, TeacherConfidenceNetImpl::encoderInput),
// for the joint counts of the layouts, every head precision, and a NaN logit, which must reach only its own
// joint. The maps are copies, so equal; the joints are sums taken in another order. Runs on the GPU machine.
TEST(FoldedNetworks, CudaAnchorDecodeMatchesLibTorchs) {
  if (!torch::cuda::is_available()) GTEST_SKIP() << "no CUDA device";
  torch::manual_seed(6);
  for (const std::int64_t joints : {14, 21}) {
    nn::A2J a2j(joints, nn::BackboneKind::ResNet18Tiny);
    a2j->to(torch::kCUDA);
    for (const c10::ScalarType type : {torch::kFloat, torch::kHalf, torch::kBFloat16}) {
      SCOPED_TRACE(std::to_string(joints) + " joints, " + c10::toString(type));
      torch::NoGradGuard noGrad;
      auto head = [&](std::int64_t channels, double scale) {
        return (torch::randn({25, channels, 11, 11}) * scale)
            .to(torch::kCUDA, type)
            .contiguous(torch::MemoryFormat::ChannelsLast);
      };
      const torch::Tensor cls = head(16 * joints, 4), reg = head(32 * joints, 20), dep = head(16 * joints, 1);
      cls[7][5][3][9].fill_(NAN);  // view 7, anchor 5 / J, joint 5 % J
      ASSERT_TRUE(nn::anchorDecodeHasKernelFor(cls));
      const nn::DecodedHeads ours = nn::decodeHeads(*a2j, cls, reg, dep, true);
      const nn::DecodedHeads theirs = nn::decodeHeads(*a2j, cls.contiguous(), reg.contiguous(), dep.contiguous(), true);
      EXPECT_FALSE(nn::anchorDecodeHasKernelFor(cls.contiguous()));
      EXPECT_TRUE(ours.teacherMaps.is_contiguous(torch::MemoryFormat::ChannelsLast));
      EXPECT_TRUE(torch::equal(ours.teacherMaps.isnan(), theirs.teacherMaps.isnan()));
      EXPECT_TRUE(torch::equal(ours.teacherMaps.nan_to_num(0), theirs.teacherMaps.nan_to_num(0)));
      EXPECT_TRUE(torch::equal(ours.joints.isnan(), theirs.joints.isnan()));
      EXPECT_EQ(ours.joints.isnan().sum().item<int>(), 3);  // the one joint of the one view
      // Crop pixels: fp32 sums of 1 936 terms near 250 px, each side a few 1e-4 px from exact.
      EXPECT_LT((ours.joints - theirs.joints).nan_to_num(0).abs().max().item<double>(), 5e-3);
      EXPECT_LT((ours.anchorJoints - theirs.anchorJoints).nan_to_num(0).abs().max().item<double>(), 5e-3);
      EXPECT_FALSE(nn::decodeHeads(*a2j, cls, reg, dep, false).teacherMaps.defined());
    }
  }
}

// Our CUDA max pool of the folded stem against LibTorch's, exactly: a max picks one of its inputs, and a NaN
// in a window wins in both. Runs on the GPU machine; CI has no GPU.
TEST(FoldedNetworks, CudaStemMaxPoolEqualsLibTorchs) {
  if (!torch::cuda::is_available()) GTEST_SKIP() << "no CUDA device";
  torch::manual_seed(5);
  const std::vector<std::vector<std::int64_t>> shapes = {
      {25, 64, 88, 88}, {3, 64, 87, 91}, {2, 8, 5, 4}, {1, 64, 1, 1}};
  for (const c10::ScalarType type : {torch::kFloat, torch::kHalf, torch::kBFloat16}) {
    for (const std::vector<std::int64_t>& shape : shapes) {
      SCOPED_TRACE(std::string(c10::toString(type)) + " " + c10::str(c10::IntArrayRef(shape)));
      torch::NoGradGuard noGrad;
      torch::Tensor x = (torch::randn(shape) * 3).to(torch::kCUDA, type).contiguous(torch::MemoryFormat::ChannelsLast);
      x[0][3][0][0].fill_(NAN);
      ASSERT_TRUE(nn::stemMaxPoolHasKernelFor(x));
      const torch::Tensor ours = nn::stemMaxPool(x);
      const torch::Tensor theirs = at::max_pool2d(x, {3, 3}, {2, 2}, {1, 1});
      ASSERT_EQ(ours.sizes(), theirs.sizes());
      EXPECT_TRUE(ours.is_contiguous(torch::MemoryFormat::ChannelsLast));
      EXPECT_TRUE(torch::equal(ours.isnan(), theirs.isnan()));
      EXPECT_GT(ours.isnan().sum().item<int>(), 0);
      EXPECT_TRUE(torch::equal(ours.nan_to_num(0), theirs.nan_to_num(0)));
    }
  }
  // What the kernel does not take (NCHW, odd channel counts) is LibTorch's own.
  const torch::Tensor nchw = torch::randn({2, 64, 9, 9}, torch::kCUDA);
  EXPECT_FALSE(nn::stemMaxPoolHasKernelFor(nchw));
  EXPECT_TRUE(torch::equal(nn::stemMaxPool(nchw), at::max_pool2d(nchw, {3, 3}, {2, 2}, {1, 1})));
}
