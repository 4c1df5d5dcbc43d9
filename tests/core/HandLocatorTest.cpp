// Hand-centre localisation from ground truth, a seed pixel and depth alone.
#include "TestData.h"
#include "hv/core/Error.h"
#include "hv/core/HandLocator.h"

#include <gtest/gtest.h>

using namespace hv;

namespace {

const CameraIntrinsics kNyu = CameraIntrinsics::preset(Dataset::Nyu);

double errorMm(const Eigen::Vector3d& uvd, const Eigen::Vector3d& xyz) { return (kNyu.uvdToXyz(uvd) - xyz).norm(); }

test::BlobScene clutteredScene(const Eigen::Vector3d& centre) {
  test::BlobScene scene;
  scene.centreMm = centre;
  scene.table = true;
  scene.tableYMm = centre.y() + 110;    // the table top 110 mm below the blob's centre,
  scene.tableNearMm = centre.z() - 60;  // its front edge nearer to the camera than the blob
  scene.wall = true;
  scene.wallZMm = 950;
  return scene;
}

}  // namespace

TEST(HandLocator, GroundTruthRuleIsTheLayoutsMean) {
  DepthFrame frame;
  frame.intrinsics = kNyu;
  Eigen::MatrixX3d joints(14, 3);
  for (int j = 0; j < 14; ++j) joints.row(j) << j, -j, 500 + j;
  frame.groundTruthXyzMm = joints;
  const Eigen::Vector3d uvd = HandLocator::fromGroundTruth(frame, JointLayout::nyu14());
  EXPECT_LT((kNyu.uvdToXyz(uvd) - Eigen::Vector3d(6.5, -6.5, 506.5)).norm(), 1e-9);
  frame.groundTruthXyzMm.reset();
  EXPECT_THROW(HandLocator::fromGroundTruth(frame, JointLayout::nyu14()), Error);
}

TEST(HandLocator, FindsABlobInFrontOfATableAndAWall) {
  HandLocator::Options options;
  options.cubeMm = 280;
  const HandLocator locator(options);
  for (const Eigen::Vector3d& c :
       {Eigen::Vector3d(0, 0, 500), Eigen::Vector3d(-90, 30, 420), Eigen::Vector3d(120, -60, 650)}) {
    const DepthFrame frame = test::renderBlobScene(clutteredScene(c), kNyu);
    const Eigen::Vector3d found = locator.locate(frame);
    EXPECT_LT(errorMm(found, c), 10.0) << "blob at " << c.transpose();
    // Tracking from a previous centre 30 mm away gives the same answer.
    const Eigen::Vector3d tracked = locator.locate(frame, kNyu.xyzToUvd(c + Eigen::Vector3d(20, -15, 15)));
    EXPECT_LT(errorMm(tracked, c), 10.0);
    // So does a click anywhere on the blob.
    const Eigen::Vector3d click = kNyu.xyzToUvd(c + Eigen::Vector3d(25, 20, 0));
    EXPECT_LT(errorMm(locator.fromSeedPixel(frame, int(click.x()), int(click.y())), c), 10.0);
  }
}

TEST(HandLocator, IgnoresSpecklesNearerThanTheHand) {
  const Eigen::Vector3d c(10, 20, 600);
  DepthFrame frame = test::renderBlobScene(clutteredScene(c), kNyu);
  for (int k = 0; k < 40; ++k) frame.depthMm[(50 + 7 * k) * 640 + 100 + 11 * k] = 250;  // flying pixels
  EXPECT_LT(errorMm(HandLocator().locate(frame), c), 10.0);
}

TEST(HandLocator, NoHandIsAClearError) {
  DepthFrame frame;
  frame.name = "blank.png";
  frame.intrinsics = kNyu;
  frame.depthMm.assign(640 * 480, 0.0f);
  try {
    HandLocator().locate(frame);
    FAIL() << "a frame without depth has no hand";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("blank.png"), std::string::npos);
  }
  EXPECT_THROW(HandLocator().fromSeedPixel(frame, 10, 10), Error);
  EXPECT_THROW(HandLocator().fromSeedPixel(frame, 1000, 10), Error);
}

TEST(HandLocator, FindPrefersGroundTruth) {
  const Eigen::Vector3d c(10, 20, 600);
  DepthFrame frame = test::renderBlobScene(clutteredScene(c), kNyu);
  EXPECT_LT(errorMm(HandLocator().find(frame), c), 10.0);  // no ground truth: from depth
  Eigen::MatrixX3d joints = Eigen::MatrixX3d::Zero(14, 3);
  joints.col(2).setConstant(700);  // a ground truth that disagrees with the depth on purpose
  frame.groundTruthXyzMm = joints;
  frame.layoutName = "nyu14";
  EXPECT_LT(errorMm(HandLocator().find(frame), Eigen::Vector3d(0, 0, 700)), 1e-9);
}

namespace {
// The hand blob with a second hand-sized blob (a forearm raised, the other hand) nearer to the camera.
DepthFrame withNearerBlob(const Eigen::Vector3d& hand, const Eigen::Vector3d& other) {
  test::BlobScene a;
  a.centreMm = hand;
  test::BlobScene b;
  b.centreMm = other;
  DepthFrame frame = test::renderBlobScene(a, kNyu);
  const DepthFrame nearer = test::renderBlobScene(b, kNyu);
  for (size_t i = 0; i < frame.depthMm.size(); ++i) {
    if (nearer.depthMm[i] > 0 && (frame.depthMm[i] <= 0 || nearer.depthMm[i] < frame.depthMm[i]))
      frame.depthMm[i] = nearer.depthMm[i];
  }
  return frame;
}
}  // namespace

TEST(HandLocator, TrackingKeepsTheHandWhenSomethingNearerComesIntoItsCube) {
  HandLocator::Options options;
  options.cubeMm = 280;
  const HandLocator locator(options);
  const Eigen::Vector3d hand(0, 0, 520), other(110, 20, 430);
  const DepthFrame frame = withNearerBlob(hand, other);
  // Without history the nearer blob wins (it is nearest and hand-sized) ...
  EXPECT_LT(errorMm(locator.locate(frame), other), 10.0);
  // ... but following the hand from the last frame keeps it, though the other blob lies inside its cube.
  const Eigen::Vector3d last = kNyu.xyzToUvd(hand + Eigen::Vector3d(-12, 8, 5));
  EXPECT_LT(errorMm(locator.locate(frame, last), hand), 10.0);
}

TEST(HandLocator, TrackingRecoversWhenTheHandLeavesAndComesBack) {
  HandLocator::Options options;
  options.cubeMm = 280;
  const HandLocator locator(options);
  test::BlobScene away;
  away.centreMm = {260, -40, 560};  // back in view far from where it was lost
  const DepthFrame frame = test::renderBlobScene(away, kNyu);
  const Eigen::Vector3d lost = kNyu.xyzToUvd(Eigen::Vector3d(-150, 30, 480));
  EXPECT_LT(errorMm(locator.locate(frame, lost), away.centreMm), 10.0);
  DepthFrame empty = frame;
  std::fill(empty.depthMm.begin(), empty.depthMm.end(), 0.0f);
  EXPECT_THROW(locator.locate(empty, lost), Error);  // out of view: no hand, not a stale centre
}
