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
  expectErrorNaming([&] { DepthImageFile::read(file("text.png"), kNyu); }, "text.png", "not a PNG image");
}

// A copy of `from` whose PNG header claims width x height (the CRC no longer matches: nothing may read
// further than the header).
void writeWithClaimedSize(const std::string& from, const std::string& to, std::uint32_t width, std::uint32_t height) {
  std::string bytes = test::readText(from);
  for (int i = 0; i < 4; ++i) {
    bytes[16 + i] = static_cast<char>(width >> (24 - 8 * i));
    bytes[20 + i] = static_cast<char>(height >> (24 - 8 * i));
  }
  std::ofstream(to, std::ios::binary) << bytes;
}

// OpenCV would allocate what the header claims before decoding; the header is judged first.
TEST_F(DepthImageFileTest, HeadersClaimingHugeImagesAreRefusedBeforeDecoding) {
  cv::imwrite(file("whole.png"), cv::Mat(480, 640, CV_16UC1, cv::Scalar(500)));
  writeWithClaimedSize(file("whole.png"), file("wide.png"), 1u << 16, 1u << 15);  // 2^31 pixels
  expectErrorNaming([&] { DepthImageFile::read(file("wide.png")); }, "wide.png",
                    "claims 65536x32768 pixels; depth images may be at most 16384x16384");
  expectErrorNaming([&] { DepthImageFile::read(file("wide.png"), kNyu); }, "wide.png", "at most 16384x16384");
  writeWithClaimedSize(file("whole.png"), file("big.png"), 16384, 16384);  // within the limit, not the file
  expectErrorNaming([&] { DepthImageFile::read(file("big.png")); }, "big.png",
                    "claims 16384x16384 pixels, more than its");
  writeWithClaimedSize(file("whole.png"), file("other.png"), 700, 500);
  expectErrorNaming([&] { DepthImageFile::read(file("other.png"), kNyu); }, "other.png",
                    "is 700x500, the camera expects 640x480");
  writeWithClaimedSize(file("whole.png"), file("zero.png"), 0, 480);
  expectErrorNaming([&] { DepthImageFile::read(file("zero.png")); }, "zero.png", "claims 0x480 pixels");
  // A plausible size with a damaged header: the decoder's own checks refuse it.
  writeWithClaimedSize(file("whole.png"), file("crc.png"), 641, 480);
  expectErrorNaming([&] { DepthImageFile::read(file("crc.png")); }, "crc.png", "not a readable image");
  // An all-zero image is as compressible as PNGs get: the bound must let it through.
  cv::imwrite(file("zeros.png"), cv::Mat(2048, 2048, CV_16UC1, cv::Scalar(0)));
  EXPECT_EQ(DepthImageFile::read(file("zeros.png")).width(), 2048);
  std::ofstream(file("short.png"), std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIH", 14);
  expectErrorNaming([&] { DepthImageFile::read(file("short.png")); }, "short.png", "truncated");
}

TEST_F(DepthImageFileTest, NyuPackedImagesAreCheckedBeforeDecoding) {
  cv::imwrite(file("rgb.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_FLOAT_EQ(DepthImageFile::readPackedRgb(file("rgb.png"), kNyu).at(0, 0), (2 << 8) | 1);
  writeWithClaimedSize(file("rgb.png"), file("wide.png"), 1u << 16, 1u << 15);
  expectErrorNaming([&] { DepthImageFile::readPackedRgb(file("wide.png"), kNyu); }, "wide.png", "at most 16384");
  writeWithClaimedSize(file("rgb.png"), file("other.png"), 320, 240);
  expectErrorNaming([&] { DepthImageFile::readPackedRgb(file("other.png"), kNyu); }, "other.png",
                    "is 320x240, the camera expects 640x480");
  cv::imwrite(file("grey.png"), cv::Mat(480, 640, CV_16UC1, cv::Scalar(1)));
  expectErrorNaming([&] { DepthImageFile::readPackedRgb(file("grey.png"), kNyu); }, "grey.png", "8-bit RGB");
  cv::imwrite(file("rgba.png"), cv::Mat(480, 640, CV_8UC4, cv::Scalar(1, 2, 3, 4)));
  expectErrorNaming([&] { DepthImageFile::readPackedRgb(file("rgba.png"), kNyu); }, "rgba.png", "8-bit RGB");
  expectErrorNaming([&] { DepthImageFile::read(file("rgba.png"), kNyu); }, "rgba.png", "4 channels");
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
