// The procedural hand: limits, bone lengths, depth on the surface at the joints, determinism.
#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticHand.h"
#include "hv/core/SyntheticRecording.h"

#include <gtest/gtest.h>
#include <algorithm>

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

// Scene clutter (issue 29): each option is deterministic per seed, changes what the sensor sees in the
// way it says, and never changes the hand's ground truth unless it moves the hand itself.
namespace {
DepthFrame clutteredFrame(const std::string& clutter, int index, std::uint64_t seed = 11, bool sequence = false) {
  SyntheticRecordingOptions o;
  o.frames = 40;
  o.seed = seed;
  o.sequence = sequence;
  o.clutter = SceneClutter::fromNames(clutter);
  return SyntheticRecording(o).frame(index);
}
int differingPixels(const DepthFrame& a, const DepthFrame& b) {
  int n = 0;
  for (size_t i = 0; i < a.depthMm.size(); ++i) n += a.depthMm[i] != b.depthMm[i];
  return n;
}
}  // namespace

TEST(SceneClutter, NamesRoundTripAndUnknownNamesAreRefused) {
  EXPECT_FALSE(SceneClutter::fromNames("none").any());
  EXPECT_EQ(SceneClutter::fromNames("all").names(), "all");
  EXPECT_EQ(SceneClutter::fromNames("holes,torso").names(), "torso,holes");
  const SceneClutter c = SceneClutter::fromNames("second-hand,border");
  EXPECT_TRUE(c.secondHand && c.border && !c.torso && !c.table && !c.forearm && !c.holes);
  try {
    SceneClutter::fromNames("torso,cat");
    FAIL() << "an unknown name was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'cat'"), std::string::npos) << e.what();
  }
}

TEST(SceneClutter, EveryOptionIsDeterministicAndChangesTheImage) {
  for (const char* option : {"forearm", "torso", "table", "second-hand", "border", "holes", "all"}) {
    for (int index : {0, 7}) {
      const DepthFrame a = clutteredFrame(option, index), b = clutteredFrame(option, index);
      EXPECT_EQ(differingPixels(a, b), 0) << option << " frame " << index << " is not a function of the seed";
      EXPECT_GT(differingPixels(a, clutteredFrame("none", index)), 40)
          << option << " frame " << index << " changed nothing";
      EXPECT_GT(differingPixels(a, clutteredFrame(option, index, 12)), 40)
          << option << ": another seed, the same frame";
    }
  }
}

TEST(SceneClutter, SurroundingsLeaveTheHandsGroundTruthAlone) {
  for (const char* option : {"torso", "second-hand", "holes"}) {
    for (int index : {1, 2, 3}) {
      const DepthFrame plain = clutteredFrame("none", index), cluttered = clutteredFrame(option, index);
      EXPECT_TRUE(plain.groundTruthXyzMm->isApprox(*cluttered.groundTruthXyzMm)) << option;
    }
  }
}

TEST(SceneClutter, EachOptionShowsWhatItSays) {
  int forearmLeaves = 0, plainLeaves = 0, nearTable = 0, holesOnHand = 0;
  for (int index = 0; index < 12; ++index) {
    // Border: the palm's centre projects within 25 pixels of an image border.
    const DepthFrame border = clutteredFrame("border", index);
    const Eigen::MatrixX3d& bj = *border.groundTruthXyzMm;
    const Eigen::Vector3d palm = (bj.row(0) + bj.row(5) + bj.row(9) + bj.row(13) + bj.row(17)).transpose() / 5.0;
    const Eigen::Vector3d c = kNyu.xyzToUvd(palm);
    const double fromBorder =
        std::min({std::abs(c.x()), std::abs(c.x() - kNyu.width), std::abs(c.y()), std::abs(c.y() - kNyu.height)});
    EXPECT_LE(fromBorder, 25.5) << "frame " << index;
    // Forearm: reaches the image border (it leaves the image) at least as often as the plain one.
    const auto reachesBorder = [](const DepthFrame& f) {
      bool atEdge = false;
      for (int v = 0; v < kNyu.height; ++v) atEdge = atEdge || f.at(0, v) > 0 || f.at(kNyu.width - 1, v) > 0;
      for (int u = 0; u < kNyu.width; ++u) atEdge = atEdge || f.at(u, 0) > 0 || f.at(u, kNyu.height - 1) > 0;
      return atEdge;
    };
    forearmLeaves += reachesBorder(clutteredFrame("forearm", index));
    plainLeaves += reachesBorder(clutteredFrame("none", index));
    // Table: the table top seen just behind the hand's lowest joint, at that point's depth (or the hand
    // itself in front of it).
    const DepthFrame table = clutteredFrame("table", index);
    const Eigen::MatrixX3d& j = *table.groundTruthXyzMm;
    Eigen::Index lowest = 0;
    const double lowestY = j.col(1).maxCoeff(&lowest);  // the plane lies about 10 mm below it
    const Eigen::Vector3d behind(j(lowest, 0), lowestY + 10, j(lowest, 2) + 30);
    const Eigen::Vector3d at = kNyu.xyzToUvd(behind);
    const int bu = static_cast<int>(at.x()), bv = static_cast<int>(at.y());
    if (bu >= 0 && bv >= 0 && bu < kNyu.width && bv < kNyu.height && table.at(bu, bv) > behind.z() - 150 &&
        table.at(bu, bv) < behind.z() + 45) {
      ++nearTable;
    }
    // Holes: some pixels the plain frame measures on the hand read nothing.
    const DepthFrame plain = clutteredFrame("none", index), holes = clutteredFrame("holes", index);
    int lost = 0;
    for (size_t i = 0; i < plain.depthMm.size(); ++i) lost += plain.depthMm[i] > 0 && holes.depthMm[i] == 0;
    holesOnHand += lost > 20;
  }
  EXPECT_GE(forearmLeaves, 6);
  EXPECT_GE(forearmLeaves, plainLeaves);
  EXPECT_GE(nearTable, 8);
  EXPECT_GE(holesOnHand, 8);
}

TEST(SceneClutter, ASequenceKeepsItsBodyInPlace) {
  // The torso is placed once per sequence: far from the hand, consecutive frames agree there.
  const DepthFrame a = clutteredFrame("torso", 3, 4, true), b = clutteredFrame("torso", 4, 4, true);
  const DepthFrame handA = clutteredFrame("none", 3, 4, true), handB = clutteredFrame("none", 4, 4, true);
  int torsoPixels = 0, moved = 0;
  for (size_t i = 0; i < a.depthMm.size(); ++i) {
    if (handA.depthMm[i] > 0 || handB.depthMm[i] > 0 || a.depthMm[i] == 0) continue;
    ++torsoPixels;
    moved += std::abs(a.depthMm[i] - b.depthMm[i]) > 40;  // well beyond the sensor noise
  }
  EXPECT_GT(torsoPixels, 5000);
  EXPECT_LT(moved, torsoPixels / 50);
}
