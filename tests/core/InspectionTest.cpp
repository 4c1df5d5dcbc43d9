// The method logic behind the studio's inspection tools: teacher-vs-student comparison, bone-length
// checks of corrected joints and snapping a dragged joint to the rendered surface.
#include "hv/core/BoneLengthCheck.h"
#include "hv/core/HandCrop.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SurfaceSnap.h"
#include "hv/core/SyntheticHand.h"
#include "hv/core/TeacherStudentComparison.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hv {
namespace {

// 25 views whose joints sit at x = view index (so a fusion's x says which views it weighed), with the
// given logits.
FrameAnalysis analysisWithLogits(const std::vector<double>& teacher, const std::vector<double>& student) {
  FrameAnalysis a;
  for (int v = 0; v < 25; ++v) {
    ViewJoints j;
    j.xyzMm = Eigen::MatrixX3d::Zero(3, 3);
    j.xyzMm.col(0).setConstant(v);
    a.views.push_back(j);
  }
  a.teacherLogits = teacher;
  a.studentLogits = student;
  return a;
}

std::vector<double> ramp(bool down) {
  std::vector<double> v(25);
  for (int i = 0; i < 25; ++i) v[static_cast<size_t>(i)] = down ? 24 - i : i;
  return v;
}

TEST(TeacherStudentComparison, SpearmanOfKnownOrderings) {
  EXPECT_DOUBLE_EQ(TeacherStudentComparison::spearman({1, 2, 3, 4, 5}, {10, 20, 30, 40, 50}), 1.0);
  EXPECT_DOUBLE_EQ(TeacherStudentComparison::spearman({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}), -1.0);
  // Ranks 0 1 2 3 4 against 0 1 2 4 3: sum of squared rank differences 2, so 1 - 6 * 2 / (5 * 24).
  EXPECT_NEAR(TeacherStudentComparison::spearman({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7.5}), 0.9, 1e-12);
  EXPECT_EQ(TeacherStudentComparison::spearman({1}, {2}), 0.0);
}

TEST(TeacherStudentComparison, CountsSharedViewsAndFusesEachNetworksChoice) {
  SelectionOptions options;
  options.views = 3;
  const FrameAnalysis opposite = analysisWithLogits(ramp(false), ramp(true));
  const auto c = TeacherStudentComparison::of(opposite, options);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->sharedViews, 0);
  EXPECT_NEAR(c->rankCorrelation, -1.0, 1e-12);
  EXPECT_EQ(c->teacher.views, (std::vector<int>{24, 23, 22}));
  EXPECT_EQ(c->student.views, (std::vector<int>{0, 1, 2}));
  EXPECT_GT(c->teacher.xyzMm(0, 0), 22);  // the teacher's views lie at x = 22..24
  EXPECT_LT(c->student.xyzMm(0, 0), 2);

  std::vector<double> student = ramp(false);
  std::swap(student[24], student[0]);  // the student ranks view 0 first instead of view 24
  const auto close = TeacherStudentComparison::of(analysisWithLogits(ramp(false), student), options);
  EXPECT_EQ(close->sharedViews, 2);
  EXPECT_GT(close->rankCorrelation, 0.5);
  EXPECT_LT(close->rankCorrelation, 1.0);
}

TEST(TeacherStudentComparison, NothingWithoutAStudent) {
  EXPECT_FALSE(TeacherStudentComparison::of(analysisWithLogits(ramp(false), {}), SelectionOptions()).has_value());
}

TEST(BoneLengthCheck, FindsTheBoneOfAJointMovedOntoAnotherFinger) {
  const JointLayout& layout = JointLayout::handView21();
  HandPose pose;
  const Eigen::MatrixX3d truth = SyntheticHand().joints(pose);
  const BoneLengthCheck check(layout, truth);
  EXPECT_EQ(check.reference(), BoneLengthCheck::Reference::GroundTruth);
  EXPECT_TRUE(check.deviations(truth).empty());
  Eigen::MatrixX3d moved = truth;
  const auto [parent, child] = layout.bones.back();
  moved.row(child) += Eigen::RowVector3d(0, 0, 60);  // the little finger's tip, 6 cm deeper
  const std::vector<BoneLengthDeviation> odd = check.deviations(moved);
  ASSERT_EQ(odd.size(), 1u);
  EXPECT_EQ(odd[0].bone, static_cast<int>(layout.bones.size()) - 1);
  EXPECT_NEAR(odd[0].referenceMm, (truth.row(parent) - truth.row(child)).norm(), 1e-9);
  EXPECT_NEAR(odd[0].lengthMm, (moved.row(parent) - moved.row(child)).norm(), 1e-9);
}

TEST(BoneLengthCheck, ATypicalHandWithoutGroundTruthAndNothingForOtherLayouts) {
  const JointLayout& layout = JointLayout::handView21();
  const BoneLengthCheck typical(layout, std::nullopt);
  EXPECT_EQ(typical.reference(), BoneLengthCheck::Reference::TypicalHand);
  EXPECT_TRUE(typical.deviations(SyntheticHand().joints(HandPose())).empty());  // the typical hand itself
  Eigen::MatrixX3d stretched = SyntheticHand().joints(HandPose()) * 1.5;        // every bone 50 % longer
  EXPECT_EQ(typical.deviations(stretched).size(), layout.bones.size());

  const JointLayout& nyu = JointLayout::byName("nyu14");
  const BoneLengthCheck none(nyu, std::nullopt);
  EXPECT_EQ(none.reference(), BoneLengthCheck::Reference::None);
  EXPECT_TRUE(none.deviations(Eigen::MatrixX3d::Zero(nyu.jointCount(), 3)).empty());
}

TEST(SurfaceSnap, TakesTheNearestMeasuredPixelOfThatView) {
  FrameAnalysis a;
  a.crop.centreUvd = Eigen::Vector3d(320, 240, 500);
  a.crop.cubeMm = Eigen::Vector3d(250, 250, 250);
  const int size = HandCrop::kSize;
  a.renderedViewsMm.assign(static_cast<size_t>(25) * size * size, 0);
  const auto at = [&](int view, int u, int v) -> std::int32_t& {
    return a.renderedViewsMm[static_cast<size_t>(view) * size * size + static_cast<size_t>(v) * size + u];
  };
  at(3, 100, 50) = 520;
  at(3, 103, 50) = 480;  // farther from the click than the first
  const std::optional<double> snapped = SurfaceSnap::normalizedDepthNear(a, 3, {101.2, 50.4});
  ASSERT_TRUE(snapped.has_value());
  EXPECT_DOUBLE_EQ(*snapped, a.crop.normalizedDepth(520));
  EXPECT_DOUBLE_EQ(*SurfaceSnap::normalizedDepthNear(a, 3, {103.4, 51}), a.crop.normalizedDepth(480));
  EXPECT_FALSE(SurfaceSnap::normalizedDepthNear(a, 3, {140, 140}).has_value());  // no surface within 4 pixels
  EXPECT_FALSE(SurfaceSnap::normalizedDepthNear(a, 4, {100, 50}).has_value());   // that view saw nothing there
  EXPECT_FALSE(SurfaceSnap::normalizedDepthNear(a, 25, {100, 50}).has_value());  // no such view
}

}  // namespace
}  // namespace hv
