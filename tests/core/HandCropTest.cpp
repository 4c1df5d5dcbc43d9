// The official 3D-cube crop: window rule, padding, clipping, rejection and normalisation.
#include "TestData.h"
#include "hv/core/Error.h"
#include "hv/core/HandCrop.h"

#include <gtest/gtest.h>

using namespace hv;

namespace {
const CameraIntrinsics kNyu = CameraIntrinsics::preset(Dataset::Nyu);
}

TEST(HandCrop, CropTransMatchesTheOfficialFixture) {
  // The render fixture was cropped by the official code around com_2d with a 280 mm cube.
  const std::string json = test::readText(test::goldenDir() + "/render/render_golden.json");
  const auto com = test::jsonNumbers(json, "com_2d_uvd", 3);
  const auto trans = test::jsonNumbers(json, "crop_trans", 9);
  test::BlobScene scene;
  scene.centreMm = kNyu.uvdToXyz({com[0], com[1], com[2]});
  const DepthFrame frame = test::renderBlobScene(scene, kNyu);
  const HandCrop crop = HandCrop::fromFrame(frame, {com[0], com[1], com[2]}, Eigen::Vector3d::Constant(280));
  for (int i = 0; i < 9; ++i) EXPECT_EQ(crop.cropTrans(i / 3, i % 3), static_cast<float>(trans[i])) << i;
}

TEST(HandCrop, CentreMapsToTheCropCentre) {
  for (const Eigen::Vector3d& c :
       {Eigen::Vector3d(0, 0, 500), Eigen::Vector3d(40, -30, 350), Eigen::Vector3d(-80, 60, 800)}) {
    test::BlobScene scene;
    scene.centreMm = c;
    const DepthFrame frame = test::renderBlobScene(scene, kNyu);
    const Eigen::Vector3d uvd = kNyu.xyzToUvd(c);
    for (double cube : {280.0, 220.0}) {
      const HandCrop crop = HandCrop::fromFrame(frame, uvd, Eigen::Vector3d::Constant(cube));
      const Eigen::Vector2d mapped = crop.originalToCrop(uvd.head<2>());
      const double tolerance = std::max(1.0, double(crop.cropTrans(0, 0)));  // the window bounds are floored
      EXPECT_NEAR(mapped.x(), 88.0, tolerance);
      EXPECT_NEAR(mapped.y(), 88.0, tolerance);
      EXPECT_LT((crop.cropToOriginal(mapped) - uvd.head<2>()).norm(), 1e-3);
      EXPECT_GT(crop.validPixels, 1000);
    }
  }
}

TEST(HandCrop, ClipsDepthOutsideTheCube) {
  test::BlobScene scene;
  scene.wall = true;
  scene.wallZMm = 700;  // 200 mm behind the blob: outside a 280 mm cube (140 mm half depth)
  const DepthFrame frame = test::renderBlobScene(scene, kNyu);
  const HandCrop crop = HandCrop::fromFrame(frame, kNyu.xyzToUvd(scene.centreMm), Eigen::Vector3d::Constant(280));
  for (float d : crop.depthMm) EXPECT_TRUE(d == 0 || (d >= 360 && d <= 640)) << d;
}

TEST(HandCrop, HandAtTheImageBorderIsZeroPadded) {
  test::BlobScene scene;
  scene.centreMm = kNyu.uvdToXyz({8, 240, 450});  // centre 8 px from the left edge
  const DepthFrame frame = test::renderBlobScene(scene, kNyu);
  const Eigen::Vector3d uvd(8, 240, 450);
  const HandCrop crop = HandCrop::fromFrame(frame, uvd, Eigen::Vector3d::Constant(280));
  // Crop columns left of the image's column 0 are padding.
  const int firstImageColumn = static_cast<int>(std::ceil(crop.originalToCrop({0, 240}).x()));
  ASSERT_GT(firstImageColumn, 40);
  for (int v = 0; v < HandCrop::kSize; ++v) {
    for (int u = 0; u < firstImageColumn - 1; ++u) EXPECT_EQ(crop.depthMm[v * HandCrop::kSize + u], 0.0f);
  }
  EXPECT_GT(crop.validPixels, 500);
}

TEST(HandCrop, EmptyCropIsRejectedWithAClearMessage) {
  test::BlobScene scene;
  scene.centreMm = {0, 0, 500};
  DepthFrame frame = test::renderBlobScene(scene, kNyu);
  frame.name = "empty.png";
  try {
    HandCrop::fromFrame(frame, {100, 100, 500}, Eigen::Vector3d::Constant(100));  // nothing of the blob there
    FAIL() << "an empty crop must be rejected";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no valid hand"), std::string::npos) << e.what();
  }
  EXPECT_THROW(HandCrop::fromFrame(frame, {320, 240, -5}, Eigen::Vector3d::Constant(280)), Error);
  EXPECT_THROW(HandCrop::fromFrame(frame, {320, 240, std::nan("")}, Eigen::Vector3d::Constant(280)), Error);
  frame.depthMm.resize(10);
  EXPECT_THROW(HandCrop::fromFrame(frame, {320, 240, 500}, Eigen::Vector3d::Constant(280)), Error);
}

TEST(HandCrop, NormalisationPutsBackgroundAtPlusOne) {
  test::BlobScene scene;
  const DepthFrame frame = test::renderBlobScene(scene, kNyu);
  const HandCrop crop = HandCrop::fromFrame(frame, kNyu.xyzToUvd(scene.centreMm), {280, 280, 300});
  const std::vector<float> n = crop.normalized();
  for (size_t i = 0; i < n.size(); ++i) {
    if (crop.depthMm[i] == 0) {
      EXPECT_EQ(n[i], 1.0f);
    } else {
      EXPECT_NEAR(n[i], (crop.depthMm[i] - 500.0f) / 150.0f, 1e-6f);
      EXPECT_NEAR(crop.depthFromNormalized(n[i]), crop.depthMm[i], 1e-3f);
    }
  }
}
