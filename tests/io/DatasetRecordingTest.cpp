// NYU and ICVL folders as recordings: small fixtures written in their formats, and their failures.
#include "../core/TestData.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/Hands2019Recording.h"
#include "hv/io/IcvlRecording.h"
#include "hv/io/MsraRecording.h"
#include "hv/io/NyuRecording.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>
#include <matio.h>
#include <array>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace hv {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// joint_xyz(kinect, frame, joint, c) = 1000 k + 100 c + joint + frame / 10, in MATLAB's column-major layout.
std::vector<double> jointValues(size_t kinects, size_t frames) {
  std::vector<double> data(kinects * frames * 36 * 3);
  for (size_t k = 0; k < kinects; ++k)
    for (size_t n = 0; n < frames; ++n)
      for (size_t j = 0; j < 36; ++j)
        for (size_t c = 0; c < 3; ++c)
          data[k + kinects * (n + frames * (j + 36 * c))] = 1000.0 * k + 100.0 * c + j + n / 10.0;
  return data;
}

void writeMat(const std::string& path, std::vector<size_t> dims, const std::vector<double>& data,
              matio_compression compression = MAT_COMPRESSION_NONE) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  matvar_t* var = Mat_VarCreate("joint_xyz", MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(dims.size()), dims.data(),
                                const_cast<double*>(data.data()), 0);
  ASSERT_NE(var, nullptr);
  Mat_VarWrite(mat, var, compression);
  Mat_VarFree(var);
  Mat_Close(mat);
}

void writeJointData(const std::string& path, size_t kinects, size_t frames,
                    matio_compression compression = MAT_COMPRESSION_NONE) {
  writeMat(path, {kinects, frames, 36, 3}, jointValues(kinects, frames), compression);
}

void writeNyuDepth(const std::string& path, int depthMm) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  image(cv::Rect(300, 200, 40, 40)).setTo(cv::Scalar(depthMm & 0xff, depthMm >> 8, 77));  // B, G, R
  ASSERT_TRUE(cv::imwrite(path, image));
}

TEST(NyuRecording, ReadsPackedDepthAndTheFourteenJoints) {
  test::TempDir dir("hv_nyu");
  for (int i = 0; i < 3; ++i) writeNyuDepth(dir.file("depth_1_000000" + std::to_string(i + 1) + ".png"), 700 + i);
  writeJointData(dir.file("joint_data.mat"), 2, 3);
  const auto recording = openRecording(dir.path());
  ASSERT_EQ(recording->frameCount(), 3);
  EXPECT_EQ(recording->jointLayout(), "nyu14");
  const DepthFrame f = recording->frame(2);
  EXPECT_FLOAT_EQ(f.at(310, 210), 702.0f);  // (G << 8) | B, R ignored
  EXPECT_FLOAT_EQ(f.at(10, 10), 0.0f);
  ASSERT_TRUE(f.groundTruthXyzMm);
  ASSERT_EQ(f.groundTruthXyzMm->rows(), 14);
  // Joint 13 of ours is NYU's 32, Kinect 1, frame 2; y negated.
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(13, 0), 32 + 0.2);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(13, 1), -(100 + 32 + 0.2));
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(13, 2), 200 + 32 + 0.2);
}

TEST(NyuRecording, NamesTheFileWhenLabelsOrImagesAreWrong) {
  test::TempDir dir("hv_nyu_bad");
  for (int i = 0; i < 3; ++i) writeNyuDepth(dir.file("depth_1_000000" + std::to_string(i + 1) + ".png"), 700);
  writeJointData(dir.file("joint_data.mat"), 1, 2);  // one frame short
  std::string e = errorOf([&] { openRecording(dir.path()); });
  EXPECT_NE(e.find("joint_data.mat"), std::string::npos) << e;
  EXPECT_NE(e.find("2 frames"), std::string::npos) << e;

  writeJointData(dir.file("joint_data.mat"), 1, 3);
  DepthFrame sixteen;
  sixteen.intrinsics = CameraIntrinsics::preset(Dataset::Nyu);
  sixteen.depthMm.assign(640 * 480, 500);
  DepthImageFile::write(dir.file("depth_1_0000002.png"), sixteen);  // 16-bit where RGB is expected
  const auto recording = openRecording(dir.path());
  e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find("depth_1_0000002.png"), std::string::npos) << e;
  EXPECT_NE(e.find("RGB"), std::string::npos) << e;

  std::ofstream(dir.file("joint_data.mat"), std::ios::trunc) << "not a mat file";
  e = errorOf([&] { openRecording(dir.path()); });
  EXPECT_NE(e.find("joint_data.mat"), std::string::npos) << e;
}

// What `handview info` and the studio open: damage to joint_data.mat is an error naming it at open, not a bad
// crop of a depth image later.
class DamagedNyu : public ::testing::Test {
 protected:
  DamagedNyu() {
    for (int i = 0; i < 3; ++i) writeNyuDepth(dir.file("depth_1_000000" + std::to_string(i + 1) + ".png"), 700);
  }
  std::string mat() const { return dir.file("joint_data.mat"); }
  std::string openError() const {
    return errorOf([&] { openRecording(dir.path()); });
  }
  void truncateBy(std::uint64_t bytes) const {
    std::ifstream in(mat(), std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(mat(), std::ios::binary | std::ios::trunc)
        .write(all.data(), static_cast<std::streamsize>(all.size() - bytes));
  }
  void patch(std::streamoff offset, const void* bytes, size_t size) const {
    std::fstream f(mat(), std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(offset);
    f.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
  }
  test::TempDir dir{"hv_nyu_damaged"};
};

TEST_F(DamagedNyu, ATruncatedFileIsRefusedAtOpen) {
  writeJointData(mat(), 2, 3);
  ASSERT_NO_THROW(openRecording(dir.path()));
  for (std::uint64_t cut : {8, 800, 3000}) {
    writeJointData(mat(), 2, 3);
    truncateBy(cut);
    const std::string e = openError();
    EXPECT_NE(e.find("joint_data.mat: truncated"), std::string::npos) << cut << ": " << e;
  }
}

TEST_F(DamagedNyu, ATruncatedOrCorruptCompressedFileIsRefusedAtOpen) {
  writeJointData(mat(), 2, 3, MAT_COMPRESSION_ZLIB);
  const auto good = openRecording(dir.path());
  EXPECT_DOUBLE_EQ((*good->frame(2).groundTruthXyzMm)(13, 2), 200 + 32 + 0.2);
  truncateBy(8);
  std::string e = openError();
  EXPECT_NE(e.find("joint_data.mat: truncated"), std::string::npos) << e;

  writeJointData(mat(), 2, 3, MAT_COMPRESSION_ZLIB);
  const std::uint64_t size = FileSystem::fileSize(mat());
  const char garbage[] = "\x13\x57\x9b\xdf\x02\x46\x8a\xce";
  patch(static_cast<std::streamoff>(size - 24), garbage, 8);  // the compressed data, past matio's header
  e = openError();
  EXPECT_NE(e.find("joint_data.mat: the variable at byte 128"), std::string::npos) << e;
  EXPECT_TRUE(e.find("corrupt") != std::string::npos || e.find("truncated") != std::string::npos) << e;
}

// The check of compressed variables must pass every whole one, however well it compresses: a constant
// array inflates by hundreds to one, with output still pending after the last input byte.
TEST_F(DamagedNyu, WholeCompressedFilesOfAnySizeAreRead) {
  writeMat(mat(), {3, 4000, 36, 3}, std::vector<double>(3 * 4000 * 36 * 3, 500.0), MAT_COMPRESSION_ZLIB);
  EXPECT_LT(FileSystem::fileSize(mat()), 3 * 4000 * 36 * 3 * 8 / 100);
  EXPECT_DOUBLE_EQ((*openRecording(dir.path())->frame(2).groundTruthXyzMm)(5, 2), 500.0);
  writeJointData(mat(), 3, 4000, MAT_COMPRESSION_ZLIB);
  EXPECT_DOUBLE_EQ((*openRecording(dir.path())->frame(2).groundTruthXyzMm)(13, 2), 200 + 32 + 0.2);
}

TEST_F(DamagedNyu, WrongDimensionsOrTypeAreRefused) {
  writeMat(mat(), {1, 3, 35, 3}, std::vector<double>(3 * 35 * 3, 500.0));
  std::string e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz is 1 x 3 x 35 x 3"), std::string::npos) << e;
  writeMat(mat(), {3, 36, 3}, std::vector<double>(3 * 36 * 3, 500.0));  // one Kinect's, MATLAB's squeeze
  e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz is 3 x 36 x 3"), std::string::npos) << e;

  mat_t* m = Mat_CreateVer(mat().c_str(), nullptr, MAT_FT_MAT5);
  size_t dims[4] = {1, 3, 36, 3};
  std::vector<std::int32_t> ints(3 * 36 * 3, 500);
  matvar_t* var = Mat_VarCreate("joint_xyz", MAT_C_INT32, MAT_T_INT32, 4, dims, ints.data(), 0);
  Mat_VarWrite(m, var, MAT_COMPRESSION_NONE);
  Mat_VarFree(var);
  Mat_Close(m);
  e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz is not numeric"), std::string::npos) << e;
}

TEST_F(DamagedNyu, ANonFiniteOrImpossibleJointNamesTheFrame) {
  std::vector<double> data = jointValues(1, 3);
  data[0 + 1 * (1 + 3 * (32 + 36 * 0))] = std::nan("");  // frame 1, NYU joint 32 (our 13), x
  writeMat(mat(), {1, 3, 36, 3}, data);
  std::string e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz of frame 1 (depth_1_0000002.png): joint 13 is not finite"),
            std::string::npos)
      << e;

  data = jointValues(1, 3);
  data[0 + 1 * (2 + 3 * (0 + 36 * 2))] = 0;  // frame 2, joint 0, z: behind or at the camera, what zeros give
  writeMat(mat(), {1, 3, 36, 3}, data);
  e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz of frame 2 (depth_1_0000003.png): joint 0 has depth 0"),
            std::string::npos)
      << e;

  data = jointValues(1, 3);
  data[0 + 1 * (0 + 3 * (0 + 36 * 0))] = 1e200;
  writeMat(mat(), {1, 3, 36, 3}, data);
  e = openError();
  EXPECT_NE(e.find("frame 0 (depth_1_0000001.png): joint 0 lies"), std::string::npos) << e;
}

TEST_F(DamagedNyu, DimensionsClaimingMoreThanTheFileHoldsAreRefusedBeforeReading) {
  // Uncompressed MAT 5: header (128), matrix tag (8), array flags (16), dimensions tag (8), then the int32
  // dimensions: the frame count is at 128 + 8 + 16 + 8 + 4.
  writeJointData(mat(), 1, 3);
  const std::int32_t huge = 0x7fffffff, large = 400000;
  patch(164, &huge, 4);
  std::string e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz claims 1 x 2147483647 x 36 x 3 values, more than HandView reads"),
            std::string::npos)
      << e;
  patch(164, &large, 4);
  e = openError();
  EXPECT_NE(e.find("joint_data.mat: joint_xyz claims 1 x 400000 x 36 x 3 values, more than the file holds"),
            std::string::npos)
      << e;
}

void writeIcvlFixture(const test::TempDir& dir, const std::string& badLine = "") {
  FileSystem::makeDirectories(dir.file("Testing/Depth/seq"));
  std::ofstream labels(dir.file("Testing/test_seq_1.txt"));
  for (int i = 0; i < 2; ++i) {
    DepthFrame f;
    f.intrinsics = CameraIntrinsics::preset(Dataset::Icvl);
    f.depthMm.assign(320 * 240, 0);
    for (int v = 100; v < 140; ++v)
      for (int u = 140; u < 180; ++u) f.depthMm[v * 320 + u] = 300.0f + i;
    const std::string name = "seq/image_000" + std::to_string(i) + ".png";
    DepthImageFile::write(dir.file("Testing/Depth/" + name), f);
    labels << name;
    for (int j = 0; j < 16; ++j) labels << " " << 160 + j << " " << 120 - j << " " << 300 + i;
    labels << "\n";
  }
  if (!badLine.empty()) labels << badLine << "\n";
}

TEST(IcvlRecording, BackProjectsTheUvdLabels) {
  test::TempDir dir("hv_icvl");
  writeIcvlFixture(dir);
  const auto recording = openRecording(dir.path());
  ASSERT_EQ(recording->frameCount(), 2);
  EXPECT_EQ(recording->jointLayout(), "icvl16");
  const DepthFrame f = recording->frame(1);
  EXPECT_FLOAT_EQ(f.at(150, 110), 301.0f);
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Icvl);
  const Eigen::Vector3d expected = K.uvdToXyz({165, 115, 301});
  EXPECT_NEAR(((*f.groundTruthXyzMm).row(5).transpose() - expected).norm(), 0, 1e-9);
  EXPECT_EQ(openRecording(dir.file("Testing/test_seq_1.txt"))->frameCount(), 2);  // the label file itself
}

TEST(IcvlRecording, NamesTheFileAndLineOfABadLabel) {
  test::TempDir a("hv_icvl_short"), b("hv_icvl_nan");
  writeIcvlFixture(a, "seq/x.png 1 2 3");
  std::string e = errorOf([&] { openRecording(a.path()); });
  EXPECT_NE(e.find("test_seq_1.txt: line 3"), std::string::npos) << e;
  std::string nanLine = "seq/x.png";
  for (int j = 0; j < 48; ++j) nanLine += j == 7 ? " nan" : " 1";
  writeIcvlFixture(b, nanLine);
  e = errorOf([&] { openRecording(b.path()); });
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("nan"), std::string::npos) << e;
  // A listed image that does not exist fails when its frame is read, naming it.
  test::TempDir c("hv_icvl_missing");
  writeIcvlFixture(c);
  FileSystem::remove(c.file("Testing/Depth/seq/image_0001.png"));
  const auto recording = openRecording(c.path());
  e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find("image_0001.png"), std::string::npos) << e;
}

// Each class of damage to an ICVL label file is refused at open, naming the file and the line.
TEST(IcvlRecording, DamagedLabelsNameTheFileAndLine) {
  auto errorWith = [](const std::string& badLine) {
    test::TempDir dir("hv_icvl_damaged");
    writeIcvlFixture(dir, badLine);
    return errorOf([&] { openRecording(dir.path()); });
  };
  auto line = [](const std::function<std::string(int)>& value) {
    std::string text = "seq/x.png";
    for (int i = 0; i < 48; ++i) text += " " + value(i);
    return text;
  };
  std::string e = errorWith(line([](int i) { return i == 47 ? std::string("inf") : std::string("100"); }));
  EXPECT_NE(e.find("test_seq_1.txt: line 3: 'inf' is not a finite number"), std::string::npos) << e;
  e = errorWith(line([](int i) { return i == 5 ? std::string("1e999") : std::string("100"); }));
  EXPECT_NE(e.find("test_seq_1.txt: line 3: '1e999'"), std::string::npos) << e;
  e = errorWith(line([](int i) { return i == 3 ? std::string("abc") : std::string("100"); }));  // wrong type
  EXPECT_NE(e.find("test_seq_1.txt: line 3: 'abc' is not a finite number"), std::string::npos) << e;
  e = errorWith(line([](int) { return std::string("100"); }) + " 7");  // one value too many
  EXPECT_NE(e.find("test_seq_1.txt: line 3: 49 values"), std::string::npos) << e;
  // A depth of zero or less puts the joint at or behind the camera: out of range.
  e = errorWith(line([](int i) { return i == 8 ? std::string("-5") : std::string("100"); }));
  EXPECT_NE(e.find("test_seq_1.txt: line 3 (seq/x.png): joint 2 has depth -5"), std::string::npos) << e;
  // A truncated file ends mid-line: the last line is short.
  e = errorWith(line([](int) { return std::string("100"); }).substr(0, 60));
  EXPECT_NE(e.find("test_seq_1.txt: line 3:"), std::string::npos) << e;
  EXPECT_NE(e.find("values after the image name"), std::string::npos) << e;
}

// A damaged depth image is blamed when its frame is read, on the image, not the labels.
TEST(IcvlRecording, ADamagedDepthImageIsNamedWhenItsFrameIsRead) {
  test::TempDir dir("hv_icvl_png");
  writeIcvlFixture(dir);
  const std::string png = dir.file("Testing/Depth/seq/image_0001.png");
  test::writeTruncatedCopy(png, png + ".cut", FileSystem::fileSize(png) / 2);
  FileSystem::rename(png + ".cut", png);
  const auto recording = openRecording(dir.path());
  EXPECT_NO_THROW(recording->frame(0));
  std::string e = errorOf([&] { recording->frame(1); });
  EXPECT_EQ(e.find(png + ":"), 0u) << e;
  cv::imwrite(png, cv::Mat(480, 640, CV_16UC1, cv::Scalar(500)));  // NYU's size in an ICVL folder
  e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find(png + ": is 640x480, the camera expects 320x240"), std::string::npos) << e;
}

TEST(Hands2019Recording, ReadsTheAnnotationInFileOrder) {
  test::TempDir dir("hv_h2019");
  FileSystem::makeDirectories(dir.file("training_images"));
  std::ofstream labels(dir.file("training_joint_annotation.txt"));
  for (int i = 0; i < 2; ++i) {
    DepthFrame f;
    f.intrinsics = CameraIntrinsics::preset(Dataset::Hands2019);
    f.depthMm.assign(640 * 480, 0);
    f.depthMm[240 * 640 + 320] = 400.0f + i;
    const std::string name = "image_D0000000" + std::to_string(i + 1) + ".png";
    DepthImageFile::write(dir.file("training_images/" + name), f);
    labels << name;
    for (int j = 0; j < 21; ++j) labels << " " << j << " " << -j << " " << 400 + i;
    labels << "\n";
  }
  labels.close();
  const auto recording = openRecording(dir.path());
  ASSERT_EQ(recording->frameCount(), 2);
  EXPECT_EQ(recording->jointLayout(), "hands2019");
  const DepthFrame f = recording->frame(1);
  EXPECT_FLOAT_EQ(f.at(320, 240), 401.0f);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(7, 0), 7);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(7, 1), -7);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(7, 2), 401);
  std::ofstream(dir.file("training_joint_annotation.txt"), std::ios::app) << "image_x.png 1 2 3\n";
  const std::string e = errorOf([&] { openRecording(dir.path()); });
  EXPECT_NE(e.find("training_joint_annotation.txt: line 3"), std::string::npos) << e;
}

TEST(Hands2019Recording, DamagedLabelsNameTheFileAndLine) {
  auto errorWith = [](const std::string& text) {
    test::TempDir dir("hv_h2019_damaged");
    std::ofstream(dir.file("training_joint_annotation.txt")) << text;
    return errorOf([&] { openRecording(dir.path()); });
  };
  auto line = [](int bad, const std::string& value) {
    std::string text = "image_D00000001.png";
    for (int i = 0; i < 63; ++i) text += " " + (i == bad ? value : std::string(i % 3 == 2 ? "400" : "10"));
    return text + "\n";
  };
  std::string e = errorWith(line(-1, "") + line(4, "nan"));
  EXPECT_NE(e.find("training_joint_annotation.txt: line 2: 'nan' is not a finite number"), std::string::npos) << e;
  e = errorWith(line(-1, "") + line(62, "0"));
  EXPECT_NE(e.find("training_joint_annotation.txt: line 2 (image_D00000001.png): joint 20 has depth 0"),
            std::string::npos)
      << e;
  e = errorWith(line(-1, "") + line(0, "1e120"));
  EXPECT_NE(e.find("line 2 (image_D00000001.png): joint 0 lies"), std::string::npos) << e;
  e = errorWith(line(-1, "").substr(0, 50));
  EXPECT_NE(e.find("training_joint_annotation.txt: line 1:"), std::string::npos) << e;
  e = errorWith(line(7, "x12"));
  EXPECT_NE(e.find("line 1: 'x12' is not a finite number"), std::string::npos) << e;
  e = errorWith("\n\n");
  EXPECT_NE(e.find("training_joint_annotation.txt: lists no frames"), std::string::npos) << e;
}

void writeMsraBin(const std::string& path, float depth, bool truncate = false) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t header[6] = {320, 240, 100, 80, 140, 120};
  out.write(reinterpret_cast<const char*>(header), sizeof header);
  std::vector<float> box(40 * 40, depth);
  out.write(reinterpret_cast<const char*>(box.data()),
            static_cast<std::streamsize>((truncate ? 100 : box.size()) * sizeof(float)));
}

TEST(MsraRecording, ReadsTheBoxAndTurnsTheJointsIntoOurFrame) {
  test::TempDir dir("hv_msra");
  writeMsraBin(dir.file("000000_depth.bin"), 350);
  writeMsraBin(dir.file("000001_depth.bin"), 360);
  {
    std::ofstream labels(dir.file("joint.txt"));
    labels << 2 << "\n";
    for (int n = 0; n < 2; ++n) {
      for (int j = 0; j < 21; ++j) labels << j << " " << 10 + j << " " << -(300 + n) << " ";
      labels << "\n";
    }
  }
  const auto recording = openRecording(dir.path());
  ASSERT_EQ(recording->frameCount(), 2);
  EXPECT_EQ(recording->jointLayout(), "handview21");
  const DepthFrame f = recording->frame(1);
  EXPECT_FLOAT_EQ(f.at(100, 80), 360.0f);
  EXPECT_FLOAT_EQ(f.at(139, 119), 360.0f);
  EXPECT_FLOAT_EQ(f.at(140, 80), 0.0f);
  // HandView-21 joint 1 (thumb base) is MSRA's 17; y and z flip sign.
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(1, 0), 17);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(1, 1), -27);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(1, 2), 301);
  EXPECT_DOUBLE_EQ((*f.groundTruthXyzMm)(5, 0), 1);  // index base = MSRA's 1

  writeMsraBin(dir.file("000001_depth.bin"), 360, true);
  std::string e = errorOf([&] { openRecording(dir.path())->frame(1); });
  EXPECT_NE(e.find("000001_depth.bin: truncated"), std::string::npos) << e;
  writeMsraBin(dir.file("000002_depth.bin"), 360);
  e = errorOf([&] { openRecording(dir.path()); });
  EXPECT_NE(e.find("joint.txt: lists 2 frames"), std::string::npos) << e;
}

void writeMsraFixture(const test::TempDir& dir, const std::function<std::string(int, int)>& value,
                      const std::string& extra = "") {
  writeMsraBin(dir.file("000000_depth.bin"), 350);
  writeMsraBin(dir.file("000001_depth.bin"), 360);
  std::ofstream labels(dir.file("joint.txt"));
  labels << 2 << "\n";
  for (int n = 0; n < 2; ++n) {
    for (int i = 0; i < 63; ++i) labels << value(n, i) << " ";
    labels << "\n";
  }
  labels << extra;
}

std::string msraValue(int n, int i) { return std::to_string(i % 3 == 2 ? -(300 + n) : i); }

TEST(MsraRecording, DamagedLabelsNameTheFileLineAndFrame) {
  auto errorWith = [](const std::function<std::string(int, int)>& value, const std::string& extra = "") {
    test::TempDir dir("hv_msra_damaged");
    writeMsraFixture(dir, value, extra);
    return errorOf([&] { openRecording(dir.path()); });
  };
  std::string e = errorWith([](int n, int i) { return n == 1 && i == 10 ? "nan" : msraValue(n, i); });
  EXPECT_NE(e.find("joint.txt: line 3 (frame 1): 'nan' is not a finite number"), std::string::npos) << e;
  e = errorWith([](int n, int i) { return n == 0 && i == 2 ? "300" : msraValue(n, i); });  // z up: behind us
  EXPECT_NE(e.find("joint.txt: line 2 (frame 0): joint 0 has depth -300"), std::string::npos) << e;
  e = errorWith([](int n, int i) { return n == 1 && i == 62 ? "" : msraValue(n, i); });  // a value short
  EXPECT_NE(e.find("joint.txt: line 3 (frame 1): 62 values"), std::string::npos) << e;
  e = errorWith(msraValue, "1 2 3\n");
  EXPECT_NE(e.find("joint.txt: line 4: more frames than the 2"), std::string::npos) << e;
  e = errorWith([](int n, int i) { return n == 0 && i == 0 ? "one" : msraValue(n, i); });
  EXPECT_NE(e.find("line 2 (frame 0): 'one' is not a finite number"), std::string::npos) << e;
  test::TempDir cut("hv_msra_cut");
  writeMsraFixture(cut, msraValue);
  test::writeTruncatedCopy(cut.file("joint.txt"), cut.file("cut.txt"), 40);
  FileSystem::rename(cut.file("cut.txt"), cut.file("joint.txt"));
  e = errorOf([&] { openRecording(cut.path()); });
  EXPECT_NE(e.find("joint.txt: line 2 (frame 0):"), std::string::npos) << e;
}

// A .bin is read when its frame is: a header that claims another size or a box past the image, or bytes
// beyond the box, are refused before the depth is read, naming that file.
TEST(MsraRecording, DamagedDepthFilesAreNamedWhenTheirFrameIsRead) {
  test::TempDir dir("hv_msra_bin");
  writeMsraFixture(dir, msraValue);
  const auto recording = openRecording(dir.path());
  auto writeHeader = [&](std::array<std::int32_t, 6> header, size_t floats) {
    std::ofstream out(dir.file("000001_depth.bin"), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(header.data()), sizeof header);
    const std::vector<float> box(floats, 400.0f);
    out.write(reinterpret_cast<const char*>(box.data()), static_cast<std::streamsize>(box.size() * sizeof(float)));
  };
  const std::string bin = dir.file("000001_depth.bin");
  writeHeader({65536, 32768, 0, 0, 65536, 32768}, 16);  // 2^31 pixels
  std::string e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find(bin + ": says 65536x32768, MSRA frames are 320x240"), std::string::npos) << e;
  writeHeader({320, 240, 0, 0, 321, 240}, 16);
  e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find(bin + ": its hand box lies outside the image"), std::string::npos) << e;
  writeHeader({320, 240, 100, 80, 140, 120}, 40 * 40 + 3);
  e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find(bin + ": holds 6436 bytes, its header's 40x40 hand box 6424"), std::string::npos) << e;
  writeHeader({320, 240, 100, 80, 140, 120}, 40 * 40);
  EXPECT_FLOAT_EQ(recording->frame(1).at(100, 80), 400.0f);
  std::ofstream(bin, std::ios::binary | std::ios::trunc) << "abc";
  e = errorOf([&] { recording->frame(1); });
  EXPECT_NE(e.find(bin + ": shorter than its 24-byte header"), std::string::npos) << e;
  EXPECT_NO_THROW(recording->frame(0));
}

}  // namespace
}  // namespace hv
