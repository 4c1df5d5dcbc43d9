// The procedural hand: limits, bone lengths, depth on the surface at the joints, determinism.
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticHand.h"

#include <gtest/gtest.h>

using namespace hv;

namespace {
const CameraIntrinsics kNyu = CameraIntrinsics::preset(Dataset::Nyu);
}

TEST(SyntheticHand, SampledPosesRespectTheLimits) {
  const auto& L = SyntheticHand::limits();
  std::mt19937_64 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const HandPose p = SyntheticHand::samplePose(rng, {0, 0, 450});
    for (int f = 0; f < 4; ++f) {
      EXPECT_GE(p.mcpFlex[f], L.mcpFlexMin);
      EXPECT_LE(p.mcpFlex[f], L.mcpFlexMax);
      EXPECT_GE(p.pipFlex[f], 0);
      EXPECT_LE(p.pipFlex[f], L.pipMax);
      EXPECT_GE(p.dipFlex[f], L.dipMin);
      EXPECT_LE(p.dipFlex[f], L.dipMax);
      EXPECT_LE(std::abs(p.mcpAbduct[f]), L.abductMax[f]);
    }
    EXPECT_GE(p.thumbCmcFlex, L.thumbCmcFlexMin);
    EXPECT_LE(p.thumbCmcFlex, L.thumbCmcFlexMax);
    EXPECT_LE(p.thumbCmcAbduct, L.thumbCmcAbductMax);
    EXPECT_LE(p.thumbMcpFlex, L.thumbMcpMax);
    EXPECT_GE(p.thumbIpFlex, L.thumbIpMin);
    EXPECT_LE(p.thumbIpFlex, L.thumbIpMax);
    EXPECT_NEAR(p.rotation.norm(), 1.0, 1e-9);
  }
}

TEST(SyntheticHand, BoneLengthsFollowTheHandSize) {
  std::mt19937_64 rng(2);
  const JointLayout& layout = JointLayout::handView21();
  for (int i = 0; i < 20; ++i) {
    const HandShape shape = SyntheticHand::sampleShape(rng);
    const SyntheticHand hand(shape);
    const Eigen::MatrixX3d j = hand.joints(SyntheticHand::samplePose(rng, {10, 20, 500}));
    for (size_t b = 0; b < layout.bones.size(); ++b) {
      const auto [parent, child] = layout.bones[b];
      EXPECT_NEAR((j.row(child) - j.row(parent)).norm(), hand.boneLengthMm(static_cast<int>(b)), 1e-9) << b;
    }
    // Index proximal phalanx: 40 mm at a 190 mm hand, scaled by size and the finger's jitter.
    EXPECT_NEAR(hand.boneLengthMm(5), 40 * shape.handLengthMm / 190 * shape.fingerScale[1], 1e-9);
  }
}

TEST(SyntheticHand, DepthAtTheJointsLiesOnTheSurface) {
  HandPose open;  // flat open hand facing the camera, fingers up
  Eigen::Matrix3d facing;
  facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  open.rotation = Eigen::Quaterniond(facing);
  open.centreMm = {0, 0, 450};
  const SyntheticHand hand;
  SensorModel exact;
  exact.enabled = false;
  const DepthFrame frame = hand.render(open, kNyu, exact, 0);
  const Eigen::MatrixX3d& j = *frame.groundTruthXyzMm;
  int checked = 0;
  for (int joint : {5, 6, 7, 9, 10, 11, 13, 14, 15, 17, 18, 19}) {  // finger joints, all visible in this pose
    const Eigen::Vector3d uvd = kNyu.xyzToUvd(j.row(joint).transpose());
    const float d = frame.at(int(std::lround(uvd.x())), int(std::lround(uvd.y())));
    // The camera sees the front of the finger: the joint lies one finger radius behind it (at most the
    // knuckles' 12.5 mm, plus 1.5 mm where the smooth blend of palm and finger swells, plus rounding).
    EXPECT_GT(d, uvd.z() - 15) << joint;
    EXPECT_LT(d, uvd.z()) << joint;
    ++checked;
  }
  EXPECT_EQ(checked, 12);
  EXPECT_EQ(frame.layoutName, "handview21");
}

TEST(SyntheticHand, SameSeedSameFrame) {
  std::mt19937_64 a(5), b(5);
  const HandPose pa = SyntheticHand::samplePose(a, {0, 0, 500}), pb = SyntheticHand::samplePose(b, {0, 0, 500});
  const SyntheticHand hand;
  const DepthFrame fa = hand.render(pa, kNyu, SensorModel(), 9), fb = hand.render(pb, kNyu, SensorModel(), 9);
  EXPECT_EQ(fa.depthMm, fb.depthMm);
  const DepthFrame other = hand.render(pa, kNyu, SensorModel(), 10);
  EXPECT_NE(fa.depthMm, other.depthMm);  // another noise seed
  const auto measured = std::count_if(fa.depthMm.begin(), fa.depthMm.end(), [](float d) { return d > 0; });
  EXPECT_GT(measured, 3000);
}
