// The tensor twin of the fusion (TensorFusion.h, run by the batched GPU path and the trainer) against the
// host version (ViewSelection.h) on random logits and joints.
#include "TensorFusion.h"
#include "hv/core/ViewSelection.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <random>

using namespace hv;

namespace {

constexpr std::int64_t kFrames = 5, kJoints = 14;

std::vector<double> row(const torch::Tensor& t, std::int64_t f) {
  const torch::Tensor r = t[f].to(torch::kDouble).contiguous();
  return std::vector<double>(r.data_ptr<double>(), r.data_ptr<double>() + r.numel());
}

Eigen::MatrixX3d joints(const torch::Tensor& xyz) {  // (J, 3)
  const torch::Tensor c = xyz.to(torch::kDouble).contiguous();
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(c.data_ptr<double>(), c.size(0),
                                                                                     3);
}

// The host fusion of frame f: weights and fused joints.
std::pair<std::vector<double>, Eigen::MatrixX3d> hostFusion(Fusion fusion, const torch::Tensor& logits,
                                                            const torch::Tensor& xyz, std::int64_t f) {
  std::vector<Eigen::MatrixX3d> views;
  for (std::int64_t k = 0; k < xyz.size(1); ++k) views.push_back(joints(xyz[f][k]));
  const std::vector<double> w = fusionWeights(fusion, static_cast<int>(xyz.size(1)), row(logits, f));
  return {w, fuseJoints(views, w)};
}

}  // namespace

TEST(TensorFusion, EqualsTheHostFusionOnRandomData) {
  torch::manual_seed(3);
  for (int n : {1, 3, 9, 25}) {
    for (Fusion fusion : {Fusion::Confidence, Fusion::Mean}) {
      // Logits spread like a network's (a few units) and joints in mm around a hand's depth.
      const torch::Tensor logits = torch::randn({kFrames, n}, torch::kDouble) * 3;
      const torch::Tensor xyz = torch::randn({kFrames, n, kJoints, 3}, torch::kDouble) * 80 + 400;
      const torch::Tensor weights = batch::fusionWeights(fusion, logits, xyz);
      const torch::Tensor fused = batch::fuseJoints(xyz, weights);
      ASSERT_EQ(weights.sizes(), (std::vector<std::int64_t>{kFrames, n}));
      ASSERT_EQ(fused.sizes(), (std::vector<std::int64_t>{kFrames, kJoints, 3}));
      for (std::int64_t f = 0; f < kFrames; ++f) {
        const auto [w, host] = hostFusion(fusion, logits, xyz, f);
        const std::vector<double> tw = row(weights, f);
        for (int k = 0; k < n; ++k) EXPECT_NEAR(tw[k], w[k], 1e-14) << fusionName(fusion) << " N " << n;
        EXPECT_LT((joints(fused[f]) - host).cwiseAbs().maxCoeff(), 1e-10) << fusionName(fusion) << " N " << n;
      }
      // In fp32, as the GPU path runs it: the same up to float rounding.
      const torch::Tensor fused32 = batch::fuseJoints(
          xyz.to(torch::kFloat), batch::fusionWeights(fusion, logits.to(torch::kFloat), xyz.to(torch::kFloat)));
      for (std::int64_t f = 0; f < kFrames; ++f) {
        EXPECT_LT((joints(fused32[f]) - hostFusion(fusion, logits, xyz, f).second).cwiseAbs().maxCoeff(), 1e-3);
      }
    }
  }
}

// The mean needs no logits: the uniform selector with mean fusion runs no teacher.
TEST(TensorFusion, MeanFusionReadsNoLogits) {
  const torch::Tensor xyz = torch::rand({2, 3, kJoints, 3}, torch::kFloat);
  const torch::Tensor weights = batch::fusionWeights(Fusion::Mean, torch::Tensor(), xyz);
  EXPECT_TRUE(torch::allclose(weights, torch::full({2, 3}, 1.0f / 3)));
  EXPECT_TRUE(torch::allclose(batch::fuseJoints(xyz, weights), xyz.mean(1)));
  EXPECT_EQ(fusionWeights(Fusion::Mean, 3, {}), std::vector<double>(3, 1.0 / 3));
}

// fuseTopK (the trainer's L_J and held-out SELECT-N) is the host's top-k selection then confidence fusion.
TEST(TensorFusion, FuseTopKIsTopKThenConfidenceFusion) {
  torch::manual_seed(4);
  const torch::Tensor logits = torch::randn({kFrames, 25}, torch::kDouble) * 3;
  const torch::Tensor xyz = torch::randn({kFrames, 25, kJoints, 3}, torch::kDouble) * 80 + 400;
  const torch::Tensor fused = batch::fuseTopK(logits, xyz, 3);
  for (std::int64_t f = 0; f < kFrames; ++f) {
    const std::vector<double> all = row(logits, f);
    const std::vector<int> top = topK(all, 3);
    std::vector<double> chosen;
    std::vector<Eigen::MatrixX3d> views;
    for (int v : top) {
      chosen.push_back(all[v]);
      views.push_back(joints(xyz[f][v]));
    }
    const Eigen::MatrixX3d host = fuseJoints(views, fusionWeights(Fusion::Confidence, 3, chosen));
    EXPECT_LT((joints(fused[f]) - host).cwiseAbs().maxCoeff(), 1e-10) << "frame " << f;
  }
}

TEST(Fusion, HostFusionChecksItsArguments) {
  EXPECT_THROW(fusionWeights(Fusion::Confidence, 3, {1.0, 2.0}), std::exception);
  EXPECT_THROW(fuseJoints({}, {}), std::exception);
}
