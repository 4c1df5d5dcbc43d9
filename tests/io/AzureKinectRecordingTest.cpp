// Azure Kinect .mkv recordings written with libavformat in the recorder's layout, read back through HandView:
// depth, intrinsics, timestamps, the lens undistortion, and the files it must refuse.
#include "../core/TestData.h"
#include "AzureKinectTestFile.h"
#include "hv/core/Error.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/io/AzureKinectRecording.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <thread>

using namespace hv;

namespace {

void expectError(const std::function<void()>& f, const std::string& words) {
  try {
    f();
    FAIL() << "expected an error with: " << words;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

// Synthetic hand frame i (NYU's 640 x 480 camera) in the middle of a 640 x 576 image, in whole millimetres.
std::vector<std::uint16_t> handFrame(const SyntheticRecording& hands, int i) {
  const DepthFrame f = hands.frame(i);
  std::vector<std::uint16_t> mm(640 * 576, 0);
  for (int v = 0; v < f.height(); ++v)
    for (int u = 0; u < f.width(); ++u)
      mm[static_cast<size_t>(v + 48) * 640 + u] = static_cast<std::uint16_t>(std::lround(f.at(u, v)));
  return mm;
}

// A lens without distortion whose pixel intrinsics in NFOV_UNBINNED are whole numbers:
// fx = 0.4921875 * 1024 = 504, u0 = (512.5 / 1024) * 1024 - 192 - 0.5 = 320.
test::AzureKinectLens straightLens() {
  test::AzureKinectLens lens;
  lens.fx = 504.0 / 1024, lens.fy = 505.0 / 1024;
  lens.cx = (320 + 192 + 0.5) / 1024, lens.cy = (290 + 180 + 0.5) / 1024;
  return lens;
}

}  // namespace

TEST(AzureKinectRecording, SyntheticHandsRoundTrip) {
  const test::TempDir dir("hv_k4a");
  const SyntheticRecording hands(SyntheticRecordingOptions{});
  test::AzureKinectTestFile file;
  file.colourTrack = true;
  file.calibrationJson = test::azureKinectCalibrationJson(straightLens());
  file.write(dir.file("hands.mkv"), 4, [&](int i) { return handFrame(hands, i); });

  const auto recording = openRecording(dir.file("hands.mkv"));
  ASSERT_EQ(recording->frameCount(), 4);
  EXPECT_EQ(recording->name(), "hands.mkv");
  EXPECT_EQ(recording->jointLayout(), "");
  const CameraIntrinsics K = recording->intrinsics();
  EXPECT_EQ(K.width, 640);
  EXPECT_EQ(K.height, 576);
  EXPECT_NEAR(K.fx, 504, 1e-9);
  EXPECT_NEAR(K.fy, 505, 1e-9);
  EXPECT_NEAR(K.u0, 320, 1e-9);
  EXPECT_NEAR(K.v0, 290, 1e-9);
  for (int i : {3, 0, 2, 1, 3}) {  // out of order and again
    const DepthFrame f = recording->frame(i);
    const std::vector<std::uint16_t> expected = handFrame(hands, i);
    ASSERT_EQ(f.depthMm.size(), expected.size());
    size_t different = 0, measured = 0;
    for (size_t k = 0; k < expected.size(); ++k) {
      different += f.depthMm[k] != static_cast<float>(expected[k]);
      measured += expected[k] > 0;
    }
    EXPECT_EQ(different, 0u) << "frame " << i;
    EXPECT_GT(measured, 1000u);
    EXPECT_NO_THROW(f.validate());
  }
  const auto* kinect = dynamic_cast<const AzureKinectRecording*>(recording.get());
  ASSERT_NE(kinect, nullptr);
  // Block times (kept to the millisecond by libavformat's muxer) plus K4A_START_OFFSET_NS.
  EXPECT_EQ(kinect->timestampUs(0), 200011);
  EXPECT_EQ(kinect->timestampUs(1), 200011 + 33000);
  EXPECT_EQ(kinect->timestampUs(3), 200011 + 100000);
  EXPECT_NE(kinect->streamDescription().find("NFOV_UNBINNED 640x576"), std::string::npos);
  expectError([&] { recording->frame(4); }, "no frame 4");
}

TEST(AzureKinectRecording, TheSdksScalingForEachDepthMode) {
  const test::TempDir dir("hv_k4a_modes");
  const test::AzureKinectLens lens = straightLens();
  struct Mode {
    const char* name;
    int width, height, binned, cropX, cropY;
  };
  for (const Mode& m : {Mode{"NFOV_2X2BINNED", 320, 288, 512, 96, 90}, Mode{"WFOV_2X2BINNED", 512, 512, 512, 0, 0}}) {
    test::AzureKinectTestFile file;
    file.width = m.width, file.height = m.height, file.depthMode = m.name;
    file.calibrationJson = test::azureKinectCalibrationJson(lens);
    const std::string path = dir.file(std::string(m.name) + ".mkv");
    file.write(path, 1, [&](int) { return std::vector<std::uint16_t>(m.width * m.height, 700); });
    const AzureKinectRecording recording(path);
    const CameraIntrinsics K = recording.intrinsics();
    EXPECT_EQ(K.width, m.width);
    EXPECT_NEAR(K.fx, lens.fx * m.binned, 1e-9) << m.name;
    EXPECT_NEAR(K.u0, lens.cx * m.binned - m.cropX - 0.5, 1e-9) << m.name;
    EXPECT_NEAR(K.v0, lens.cy * m.binned - m.cropY - 0.5, 1e-9) << m.name;
  }
}

// The recorded image is undistorted with the Brown-Conrady model: output pixel (u, v) shows the recorded
// pixel the model maps its ray to, never a blend of two.
TEST(AzureKinectRecording, LensDistortionIsRemovedByNearestNeighbour) {
  const test::TempDir dir("hv_k4a_lens");
  test::AzureKinectLens lens = straightLens();
  lens.k = {0.55, -0.02, -0.003, 0.89, 0.086, -0.014};  // a retail device's depth lens
  lens.p1 = 2.1e-5, lens.p2 = -7.2e-5;
  test::AzureKinectTestFile file;
  file.calibrationJson = test::azureKinectCalibrationJson(lens);
  // Each pixel's value says where it was recorded: u in the low byte, v in the high byte (mod 256).
  std::vector<std::uint16_t> coded(640 * 576);
  for (int v = 0; v < 576; ++v)
    for (int u = 0; u < 640; ++u) coded[v * 640 + u] = static_cast<std::uint16_t>((u % 256) | ((v % 256) << 8));
  // And a step between two depths, to see that no value between them appears.
  std::vector<std::uint16_t> step(640 * 576);
  for (int v = 0; v < 576; ++v)
    for (int u = 0; u < 640; ++u) step[v * 640 + u] = u < 300 ? 500 : 900;
  file.write(dir.file("lens.mkv"), 2, [&](int i) { return i == 0 ? coded : step; });
  const AzureKinectRecording recording(dir.file("lens.mkv"));
  const CameraIntrinsics K = recording.intrinsics();

  const DepthFrame f = recording.frame(0);
  int checked = 0, agree = 0, moved = 0;
  for (int v = 0; v < 576; v += 7) {
    for (int u = 0; u < 640; u += 7) {
      const double x = (u - K.u0) / K.fx, y = (v - K.v0) / K.fy, r2 = x * x + y * y;
      const auto& k = lens.k;
      const double radial = (1 + r2 * (k[0] + r2 * (k[1] + r2 * k[2]))) / (1 + r2 * (k[3] + r2 * (k[4] + r2 * k[5])));
      const double xd = x * radial + 2 * lens.p1 * x * y + lens.p2 * (r2 + 2 * x * x);
      const double yd = y * radial + lens.p1 * (r2 + 2 * y * y) + 2 * lens.p2 * x * y;
      const double us = xd * K.fx + K.u0, vs = yd * K.fy + K.v0;
      if (us < 1 || vs < 1 || us > 638 || vs > 574) continue;
      const int value = static_cast<int>(f.at(u, v));
      const int ur = value & 0xFF, vr = value >> 8;
      ++checked;
      moved += std::lround(us) != u || std::lround(vs) != v;
      // Nearest neighbour: the recorded pixel whose centre is closest, give or take a rounding tie.
      const auto close = [](int got, double want) {
        const int d = std::abs(got - static_cast<int>(std::lround(want)) % 256);
        return d <= 1 || d >= 255;
      };
      agree += close(ur, us) && close(vr, vs);
    }
  }
  EXPECT_GT(checked, 4000);
  EXPECT_GT(moved, checked / 2);  // the lens moves most pixels: the test would see a missing undistortion
  EXPECT_EQ(agree, checked);

  const DepthFrame edge = recording.frame(1);
  int near = 0, far = 0;
  for (float d : edge.depthMm) {
    EXPECT_TRUE(d == 0 || d == 500 || d == 900) << d;
    near += d == 500, far += d == 900;
  }
  EXPECT_GT(near, 100000);
  EXPECT_GT(far, 100000);
}

TEST(AzureKinectRecording, FramesReadFromSeveralThreadsAtOnce) {
  const test::TempDir dir("hv_k4a_threads");
  test::AzureKinectTestFile file;
  file.width = 320, file.height = 288, file.depthMode = "NFOV_2X2BINNED";
  file.write(dir.file("t.mkv"), 12, [](int i) { return std::vector<std::uint16_t>(320 * 288, 400 + 10 * i); });
  const AzureKinectRecording recording(dir.file("t.mkv"));
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 6; ++round) {
        for (int i = (t + round) % 12; i < 12; i += 3) {
          const DepthFrame f = recording.frame(i);
          const float centre = f.at(160, 144);
          wrong[t] += centre != 400 + 10 * i;
        }
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

TEST(AzureKinectRecording, RecordingsWithoutUsableDepthAreRefusedWithTheReason) {
  const test::TempDir dir("hv_k4a_refused");
  const auto flat = [](int) { return std::vector<std::uint16_t>(640 * 576, 600); };

  test::AzureKinectTestFile colourOnly;
  colourOnly.colourTrack = true;
  colourOnly.depthTrackName = "IR";  // an IR track is no depth
  colourOnly.write(dir.file("colour.mkv"), 2, flat);
  expectError([&] { openRecording(dir.file("colour.mkv")); }, dir.file("colour.mkv") + ": holds no DEPTH track");

  test::AzureKinectTestFile otherFormat;
  otherFormat.depthFourcc = MKTAG('Y', '1', '6', ' ');
  otherFormat.write(dir.file("y16.mkv"), 2, flat);
  expectError([&] { openRecording(dir.file("y16.mkv")); }, "not b16g");

  test::AzureKinectTestFile noCalibration;
  noCalibration.calibrationJson.reset();
  noCalibration.write(dir.file("nocal.mkv"), 2, flat);
  expectError([&] { openRecording(dir.file("nocal.mkv")); }, dir.file("nocal.mkv") + ": holds no calibration.json");

  test::AzureKinectLens colourLensOnly;
  colourLensOnly.location = "CALIBRATION_CameraLocationPV1";
  test::AzureKinectTestFile noDepthCamera;
  noDepthCamera.calibrationJson = test::azureKinectCalibrationJson(colourLensOnly);
  noDepthCamera.write(dir.file("nod0.mkv"), 2, flat);
  expectError([&] { openRecording(dir.file("nod0.mkv")); }, "holds no depth camera");

  test::AzureKinectLens theta;
  theta.model = "CALIBRATION_LensDistortionModelTheta";
  test::AzureKinectTestFile otherLens;
  otherLens.calibrationJson = test::azureKinectCalibrationJson(theta);
  otherLens.write(dir.file("theta.mkv"), 2, flat);
  expectError([&] { openRecording(dir.file("theta.mkv")); }, "not Brown-Conrady");

  test::AzureKinectTestFile brokenJson;
  brokenJson.calibrationJson = std::string("{\"CalibrationInformation\": [");
  brokenJson.write(dir.file("json.mkv"), 2, flat);
  expectError([&] { openRecording(dir.file("json.mkv")); }, dir.file("json.mkv") + ": calibration.json");

  test::AzureKinectTestFile wrongSize;
  wrongSize.width = 600, wrongSize.height = 400;
  wrongSize.write(dir.file("size.mkv"), 1, [](int) { return std::vector<std::uint16_t>(600 * 400, 600); });
  expectError([&] { openRecording(dir.file("size.mkv")); }, "600x400 in mode NFOV_UNBINNED, which is no Azure Kinect");

  test::AzureKinectTestFile passive;
  passive.depthMode = "PASSIVE_IR";
  passive.width = passive.height = 1024;
  passive.write(dir.file("passive.mkv"), 1, [](int) { return std::vector<std::uint16_t>(1024 * 1024, 0); });
  expectError([&] { openRecording(dir.file("passive.mkv")); }, "PASSIVE_IR");

  test::AzureKinectTestFile farFuture;  // its timestamps would overflow 64 bits
  farFuture.startOffsetNs = std::numeric_limits<std::int64_t>::max();
  farFuture.write(dir.file("offset.mkv"), 1, flat);
  expectError([&] { openRecording(dir.file("offset.mkv")); }, "K4A_START_OFFSET_NS is not a number of nanoseconds");

  std::ofstream(dir.file("text.mkv")) << "not a recording at all";
  expectError([&] { openRecording(dir.file("text.mkv")); }, dir.file("text.mkv") + ": not a Matroska file");
}

// A recording cut short (the recorder killed, a copy interrupted) is refused when it is opened, wherever
// the cut falls, not when the missing frame is asked for.
TEST(AzureKinectRecording, ATruncatedRecordingIsRefusedAtOpen) {
  const test::TempDir dir("hv_k4a_truncated");
  test::AzureKinectTestFile file;
  file.width = 320, file.height = 288, file.depthMode = "NFOV_2X2BINNED";
  file.write(dir.file("whole.mkv"), 6, [](int i) { return std::vector<std::uint16_t>(320 * 288, 500 + i); });
  const std::string whole = test::readText(dir.file("whole.mkv"));
  ASSERT_EQ(AzureKinectRecording(dir.file("whole.mkv")).frameCount(), 6);
  for (double keep : {0.9, 0.6, 0.3, 0.05}) {
    const std::string cut = dir.file("cut.mkv");
    std::ofstream(cut, std::ios::binary) << whole.substr(0, static_cast<size_t>(whole.size() * keep));
    try {
      AzureKinectRecording recording(cut);
      FAIL() << "opened a file cut to " << keep << " of its size, with " << recording.frameCount() << " frames";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(cut + ": ", 0), 0u) << e.what();
    }
  }
}
