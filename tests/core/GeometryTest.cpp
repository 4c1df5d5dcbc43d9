// Camera presets, joint layouts, the virtual camera rig and the per-view joint mappings.
#include "TestData.h"
#include "hv/core/CameraIntrinsics.h"
#include "hv/core/Error.h"
#include "hv/core/HandCrop.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/VirtualCameraRig.h"

#include <gtest/gtest.h>
#include <set>

using namespace hv;

TEST(CameraIntrinsics, UvdXyzRoundTrip) {
  for (Dataset d : {Dataset::Nyu, Dataset::Icvl, Dataset::Hands2019, Dataset::Msra, Dataset::Generic}) {
    const CameraIntrinsics K = CameraIntrinsics::preset(d);
    EXPECT_EQ(datasetFromName(datasetName(d)), d);
    const Eigen::Vector3d uvd(123.25, 77.5, 612.0);
    EXPECT_LT((K.xyzToUvd(K.uvdToXyz(uvd)) - uvd).norm(), 1e-9);
    EXPECT_DOUBLE_EQ(K.uvdToXyz({K.u0, K.v0, 500}).x(), 0.0);
  }
  EXPECT_THROW(datasetFromName("kinect2"), Error);
  EXPECT_DOUBLE_EQ(nyuTestCubeMm(2439), 280.0);
  EXPECT_NEAR(nyuTestCubeMm(2440), 233.3333333, 1e-6);
}

TEST(JointLayout, LayoutsAreConsistent) {
  for (const char* name : {"nyu14", "icvl16", "hands2019", "handview21"}) {
    const std::string layoutName = name;  // a named string: g++ 13 warns on references bound through temporaries
    const JointLayout& l = JointLayout::byName(layoutName);
    EXPECT_EQ(l.jointFingers.size(), l.jointNames.size()) << name;
    std::set<int> children;
    for (auto [parent, child] : l.bones) {
      EXPECT_TRUE(parent >= 0 && parent < l.jointCount() && child >= 0 && child < l.jointCount()) << name;
      EXPECT_TRUE(children.insert(child).second) << name << ": joint " << child << " has two parents";
    }
    EXPECT_EQ(static_cast<int>(l.bones.size()), l.jointCount() - 1) << name << " is a tree";
  }
  EXPECT_EQ(JointLayout::nyu14().jointCount(), 14);
  EXPECT_EQ(JointLayout::icvl16().jointCount(), 16);
  EXPECT_EQ(JointLayout::icvl16().centreJoints, (std::vector<int>{0, 1, 3, 4, 6, 7, 9, 10, 12, 13, 15}));
  EXPECT_THROW(JointLayout::byName("mano"), Error);
}

TEST(JointLayout, Hands2019MapsOntoHandView21ByName) {
  const auto& map = JointLayout::hands2019ToHandView21();
  const JointLayout &file = JointLayout::hands2019(), &ours = JointLayout::handView21();
  std::set<int> used(map.begin(), map.end());
  EXPECT_EQ(used.size(), 21u);
  for (int i = 0; i < 21; ++i) EXPECT_EQ(ours.jointFingers[i], file.jointFingers[map[i]]) << ours.jointNames[i];
  // Bones map onto bones: the same skeleton in both orders.
  std::set<std::pair<int, int>> fileBones(file.bones.begin(), file.bones.end());
  for (auto [p, c] : ours.bones) EXPECT_TRUE(fileBones.count({map[p], map[c]})) << ours.jointNames[c];
}

TEST(JointLayout, CentreRuleUsesTheListedJoints) {
  Eigen::MatrixX3d joints = Eigen::MatrixX3d::Zero(16, 3);
  joints(2, 0) = 1000;  // ICVL joint 2 (thumb mid) is not part of the centre rule
  joints(0, 0) = 110;
  EXPECT_DOUBLE_EQ(JointLayout::icvl16().centreFromJoints(joints).x(), 10.0);
  EXPECT_THROW(JointLayout::nyu14().centreFromJoints(joints), Error);
}

TEST(VirtualCameraRig, MatricesMatchTheOfficialOnes) {
  const std::string dir = test::goldenDir() + "/render/";
  const std::string json = test::readText(dir + "render_golden.json");
  const auto K = test::jsonNumbers(json, "intrinsics", 4);
  const auto com = test::jsonNumbers(json, "com_2d_uvd", 3);
  const CameraIntrinsics intr{K[0], K[1], K[2], K[3], 640, 480};
  const Eigen::Vector3d centre = intr.uvdToXyz({com[0], com[1], com[2]});
  const auto golden = test::readRaw<float>(dir + "render_view_matrices_f32.bin");
  ASSERT_EQ(golden.size(), 25u * 16);
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  double worst = 0;
  for (int n = 0; n < 25; ++n) {
    const Eigen::Matrix4d m = rig.viewMatrix(n, centre);
    for (int i = 0; i < 16; ++i) worst = std::max(worst, std::abs(m(i / 4, i % 4) - golden[16 * n + i]));
  }
  std::cout << "largest difference to the official float32 view matrices: " << worst << "\n";
  EXPECT_LT(worst, 1e-4);
  EXPECT_TRUE(rig.viewMatrix(12, centre).isIdentity(0));
}

TEST(VirtualCameraRig, GridOrderSubsetsAndInverse) {
  const VirtualCameraRig rig = VirtualCameraRig::grid25();
  ASSERT_EQ(rig.size(), 25);
  EXPECT_NEAR(rig.elevationRad(0), -M_PI / 3, 1e-12);
  EXPECT_NEAR(rig.azimuthRad(4), M_PI / 3, 1e-12);  // n = 5i + j: azimuth varies fastest
  EXPECT_NEAR(rig.elevationRad(20), M_PI / 3, 1e-12);
  for (int n : {1, 3, 9, 15, 25}) {
    const auto subset = VirtualCameraRig::uniformSubset(n);
    EXPECT_EQ(static_cast<int>(subset.size()), n);
    EXPECT_TRUE(std::find(subset.begin(), subset.end(), 12) != subset.end());
  }
  EXPECT_THROW(VirtualCameraRig::uniformSubset(4), Error);
  const Eigen::Vector3d c(10, -20, 480);
  for (int n = 0; n < 25; ++n) {
    EXPECT_TRUE((rig.viewMatrix(n, c) * rig.inverseViewMatrix(n, c)).isIdentity(1e-12));
  }
  const VirtualCameraRig a = VirtualCameraRig::random(7, 42), b = VirtualCameraRig::random(7, 42),
                         other = VirtualCameraRig::random(7, 43);
  for (int n = 0; n < 7; ++n) {
    EXPECT_EQ(a.elevationRad(n), b.elevationRad(n));
    EXPECT_LE(std::abs(a.azimuthRad(n)), M_PI / 3);
  }
  EXPECT_NE(a.elevationRad(0), other.elevationRad(0));
}

TEST(RayTriangulation, TwoViewClicksRecoverAPoint) {
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  test::BlobScene scene;
  scene.centreMm = {30, -15, 520};
  const DepthFrame frame = test::renderBlobScene(scene, K);
  const HandCrop crop = HandCrop::fromFrame(frame, K.xyzToUvd(scene.centreMm), Eigen::Vector3d::Constant(280));
  const ViewGeometry geometry(crop, K, VirtualCameraRig::grid25());
  const Eigen::Vector3d joint(52, -41, 497);
  for (auto [a, b] : {std::pair{6, 18}, std::pair{12, 14}, std::pair{0, 24}}) {
    // A click lands on a gallery pixel: a quarter of a crop pixel at the gallery's usual size.
    auto click = [&](int view, double quantum) {
      const Eigen::Vector3d uvd = geometry.originalXyzToCrop(view, joint);
      Eigen::Vector2d uv = uvd.head<2>();
      if (quantum > 0) uv = (uv / quantum).array().round().matrix() * quantum;
      return geometry.viewRay(view, uv);
    };
    const Eigen::Vector3d exact = RayTriangulation::closestPoint({click(a, 0), click(b, 0)});
    EXPECT_LT((exact - joint).norm(), 1e-6) << a << "," << b;
    EXPECT_LT(RayTriangulation::distance(click(a, 0), joint), 1e-6);
    const Eigen::Vector3d clicked = RayTriangulation::closestPoint({click(a, 0.25), click(b, 0.25)});
    EXPECT_LT((clicked - joint).norm(), 1.0) << a << "," << b;
  }
  // One view twice says nothing about depth.
  const Ray ray = geometry.viewRay(7, {88, 88});
  EXPECT_THROW(RayTriangulation::closestPoint({ray, ray}), Error);
  EXPECT_THROW(RayTriangulation::closestPoint({ray}), Error);
}

TEST(ViewGeometry, JointRoundTripThroughEveryView) {
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  test::BlobScene scene;
  scene.centreMm = {30, -15, 520};
  const DepthFrame frame = test::renderBlobScene(scene, K);
  const HandCrop crop = HandCrop::fromFrame(frame, K.xyzToUvd(scene.centreMm), Eigen::Vector3d::Constant(280));
  const ViewGeometry geometry(crop, K, VirtualCameraRig::grid25());
  double worst = 0;
  for (int n = 0; n < 25; ++n) {
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(30, -15, 520), Eigen::Vector3d(-60, 40, 580), Eigen::Vector3d(95, 70, 455)}) {
      const Eigen::Vector3d uvd = geometry.originalXyzToCrop(n, p);
      worst = std::max(worst, (geometry.cropToOriginalXyz(n, uvd) - p).norm());
    }
  }
  EXPECT_LT(worst, 1e-3);
  // The rotation centre is a fixed point of every view.
  const Eigen::Vector3d centreInView = geometry.originalXyzToCrop(3, crop.centreXyzMm);
  const Eigen::Vector3d centreInOriginal = geometry.originalXyzToCrop(12, crop.centreXyzMm);
  EXPECT_LT((centreInView - centreInOriginal).norm(), 1e-9);
}
