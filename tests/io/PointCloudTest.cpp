// Point clouds to PCD/PLY and back, and the flying-pixel pre-filter on a synthetic crop.
#include "../core/TestData.h"

#include "hv/core/Error.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/io/CropOutlierFilter.h"
#include "hv/io/PointCloudFile.h"

#include <gtest/gtest.h>
#include <fstream>
#include <random>
#include <set>

namespace hv {
namespace {

struct CropScene {
  HandCrop crop;
  CameraIntrinsics camera;
};

CropScene syntheticCrop() {
  SyntheticRecordingOptions o;
  o.frames = 1;
  o.seed = 42;
  const DepthFrame frame = SyntheticRecording(o).frame(0);
  const Eigen::Vector3d centre = HandLocator::fromGroundTruth(frame, JointLayout::handView21());
  return {HandCrop::fromFrame(frame, centre, Eigen::Vector3d::Constant(280)), frame.intrinsics};
}

TEST(PointCloudFile, PcdAndPlyRoundTrip) {
  test::TempDir dir("hv_clouds");
  const CropScene s = syntheticCrop();
  const std::vector<Eigen::Vector3f> points = PointCloudFile::fromCrop(s.crop, s.camera);
  ASSERT_EQ(static_cast<int>(points.size()), s.crop.validPixels);
  for (const char* name : {"hand.pcd", "hand.ply"}) {
    PointCloudFile::write(dir.file(name), points);
    const std::vector<Eigen::Vector3f> back = PointCloudFile::read(dir.file(name));
    ASSERT_EQ(back.size(), points.size()) << name;
    float worst = 0;
    for (size_t i = 0; i < points.size(); ++i) worst = std::max(worst, (back[i] - points[i]).norm());
    EXPECT_LT(worst, 1e-4f) << name;
  }
  const std::vector<Eigen::Vector3f> coarse = PointCloudFile::downsampled(points, 10);
  EXPECT_LT(coarse.size(), points.size() / 4);
  EXPECT_GT(coarse.size(), 10u);
}

TEST(PointCloudFile, BadInputNamesTheFile) {
  test::TempDir dir("hv_clouds_bad");
  const std::vector<Eigen::Vector3f> one = {Eigen::Vector3f(1, 2, 3)};
  EXPECT_THROW(PointCloudFile::write(dir.file("x.xyz"), one), Error);
  EXPECT_THROW(PointCloudFile::write(dir.file("x.pcd"), {}), Error);
  std::ofstream(dir.file("broken.pcd")) << "# .PCD v0.7\nFIELDS x y\nPOINTS 9\nDATA binary\n";
  try {
    PointCloudFile::read(dir.file("broken.pcd"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.pcd"), std::string::npos);
  }
}

// PCL would size its buffer from these counts before reading a point: refused from the header.
TEST(PointCloudFile, HeadersClaimingMorePointsThanTheFileHoldsAreRefused) {
  test::TempDir dir("hv_clouds_huge");
  std::ofstream(dir.file("huge.pcd")) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                         "WIDTH 2147483648\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2147483648\n"
                                         "DATA binary\n";
  std::ofstream(dir.file("huge.ply")) << "ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\n"
                                         "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (const char* name : {"huge.pcd", "huge.ply"}) {
    try {
      PointCloudFile::read(dir.file(name));
      FAIL() << name;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(dir.file(name) + ": its header claims 2147483648 points, more than its"),
                std::string::npos)
          << e.what();
    }
  }
}

// Flying pixels: isolated depths between the hand and the background, as a sensor mixes them at edges.
TEST(CropOutlierFilter, RemovesFlyingPixelsAndKeepsTheHand) {
  for (auto method : {CropOutlierFilterOptions::Method::Statistical, CropOutlierFilterOptions::Method::Radius}) {
    CropScene s = syntheticCrop();
    const int hand = s.crop.validPixels;
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> pixel(20, HandCrop::kSize - 21);
    std::uniform_real_distribution<double> offset(35, 110);
    std::set<int> flying;
    while (flying.size() < 60) {
      const int i = pixel(rng) * HandCrop::kSize + pixel(rng);
      if (s.crop.depthMm[static_cast<size_t>(i)] > 0) continue;
      s.crop.depthMm[static_cast<size_t>(i)] = static_cast<float>(s.crop.centreUvd.z() - offset(rng));
      flying.insert(i);
    }
    s.crop.validPixels += 60;
    CropOutlierFilterOptions o;
    o.method = method;
    const int removed = CropOutlierFilter::apply(s.crop, s.camera, o);
    int flyingLeft = 0;
    for (int i : flying) flyingLeft += s.crop.depthMm[static_cast<size_t>(i)] > 0;
    EXPECT_LE(flyingLeft, 6) << "method " << int(method);
    EXPECT_LE(removed - (60 - flyingLeft), hand * 3 / 100) << "method " << int(method) << ": too much hand removed";
    EXPECT_EQ(s.crop.validPixels, hand + 60 - removed);
  }
}

}  // namespace
}  // namespace hv
