// Depth PNG reading and writing, bad input, and the crop's resize rule checked against OpenCV itself.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/HandCrop.h"
#include "hv/io/DepthImageFile.h"

#include <gtest/gtest.h>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace hv;

namespace {

const CameraIntrinsics kNyu = CameraIntrinsics::preset(Dataset::Nyu);

class DepthImageFileTest : public ::testing::Test {
 protected:
  test::TempDir dir{"hv_io_test"};
  std::string file(const std::string& name) const { return dir.file(name); }
};

void expectErrorNaming(const std::function<void()>& f, const std::string& path, const std::string& problem) {
  try {
    f();
    FAIL() << "expected an error for " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

}  // namespace

TEST_F(DepthImageFileTest, RoundTripKeepsMillimetres) {
  test::BlobScene scene;
  scene.wall = true;
  const DepthFrame frame = test::renderBlobScene(scene, kNyu);
  DepthImageFile::write(file("a.png"), frame);
  EXPECT_FALSE(FileSystem::exists(file("a.png.part.png")));
  const DepthFrame back = DepthImageFile::read(file("a.png"), kNyu);
  EXPECT_EQ(back.depthMm, frame.depthMm);
  EXPECT_EQ(back.name, "a.png");
  EXPECT_EQ(DepthImageFile::read(file("a.png")).intrinsics.fx, kNyu.fx);  // the camera of a 640x480 image
  EXPECT_EQ(DepthImageFile::cameraForSize(320, 240).fx, CameraIntrinsics::preset(Dataset::Icvl).fx);
  EXPECT_EQ(DepthImageFile::cameraForSize(1024, 768).u0, 512);
}

TEST_F(DepthImageFileTest, BadFilesNameTheFileAndTheProblem) {
  expectErrorNaming([&] { DepthImageFile::read(file("none.png"), kNyu); }, "none.png", "no such file");
  cv::imwrite(file("eight.png"), cv::Mat(480, 640, CV_8UC1, cv::Scalar(7)));
  expectErrorNaming([&] { DepthImageFile::read(file("eight.png"), kNyu); }, "eight.png", "16-bit");
  cv::imwrite(file("rgb.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3)));
  expectErrorNaming([&] { DepthImageFile::read(file("rgb.png"), kNyu); }, "rgb.png", "channels");
  cv::imwrite(file("small.png"), cv::Mat(240, 320, CV_16UC1, cv::Scalar(500)));
  expectErrorNaming([&] { DepthImageFile::read(file("small.png"), kNyu); }, "small.png", "320x240");
  cv::imwrite(file("whole.png"), cv::Mat(480, 640, CV_16UC1, cv::Scalar(500)));
  test::writeTruncatedCopy(file("whole.png"), file("cut.png"), FileSystem::fileSize(file("whole.png")) / 3);
  expectErrorNaming([&] { DepthImageFile::read(file("cut.png"), kNyu); }, "cut.png", "");
  std::ofstream(file("text.png")) << "not an image";
  expectErrorNaming([&] { DepthImageFile::read(file("text.png"), kNyu); }, "text.png", "not a readable image");
}

// HandCrop reimplements cv::resize(INTER_NEAREST); for any window size the pixels must be OpenCV's.
TEST(HandCropAgainstOpenCv, NearestNeighbourResizeMatches) {
  cv::Mat depth(480, 640, CV_16UC1);
  cv::randu(depth, 400, 600);
  DepthFrame frame;
  frame.intrinsics = kNyu;
  frame.depthMm.assign(depth.begin<std::uint16_t>(), depth.end<std::uint16_t>());
  for (double z : {410.0, 433.3, 455.5, 500.0, 611.0, 777.0, 901.0}) {  // windows that fit the image
    for (double cubeY : {280.0, 250.0, 300.0}) {
      const Eigen::Vector3d centre(320.3, 241.7, z), cube(280, cubeY, 3000);  // deep: no depth clipping
      const HandCrop crop = HandCrop::fromFrame(frame, centre, cube);
      // The official steps with OpenCV: window (all inside the image here), resize, paste.
      const int xs = int(std::floor(centre.x() - cube.x() * kNyu.fx / (2 * z)));
      const int xe = int(std::floor(centre.x() + cube.x() * kNyu.fx / (2 * z)));
      const int ys = int(std::floor(centre.y() - cube.y() * kNyu.fy / (2 * z)));
      const int ye = int(std::floor(centre.y() + cube.y() * kNyu.fy / (2 * z)));
      const int wb = xe - xs, hb = ye - ys;
      const cv::Size size = wb > hb ? cv::Size(176, int(std::nearbyint(hb * 176.0 / wb)))
                                    : cv::Size(int(std::nearbyint(wb * 176.0 / hb)), 176);
      cv::Mat resized;
      cv::resize(depth(cv::Rect(xs, ys, wb, hb)), resized, size, 0, 0, cv::INTER_NEAREST);
      const int xoff = int(std::floor(88 - size.width / 2.0)), yoff = int(std::floor(88 - size.height / 2.0));
      int mismatches = 0;
      for (int v = 0; v < size.height; ++v) {
        for (int u = 0; u < size.width; ++u) {
          mismatches += crop.depthMm[(yoff + v) * 176 + xoff + u] != resized.at<std::uint16_t>(v, u);
        }
      }
      EXPECT_EQ(mismatches, 0) << "z " << z << " window " << wb << "x" << hb;
    }
  }
}
