// RealSense .bag recordings written with librosbag in librealsense's layout, read back through HandView:
// depth scaled by the recorded depth units, intrinsics, timestamps, and the bags it must refuse.
#include "../core/TestData.h"
#include "RealSenseBagTestFile.h"
#include "hv/core/Error.h"
#include "hv/core/Log.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/io/RealSenseBagRecording.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <functional>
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

// Synthetic hand frame i in depth units of `unitMm`.
std::vector<std::uint16_t> handRaw(const SyntheticRecording& hands, int i, double unitMm) {
  const DepthFrame f = hands.frame(i);
  std::vector<std::uint16_t> raw(f.depthMm.size());
  for (size_t k = 0; k < raw.size(); ++k) raw[k] = static_cast<std::uint16_t>(std::lround(f.depthMm[k] / unitMm));
  return raw;
}

test::RealSenseBagTestFile smallBag() {
  test::RealSenseBagTestFile file;
  file.camera.width = 64, file.camera.height = 48;
  file.camera.fx = file.camera.fy = 60, file.camera.u0 = 31.5, file.camera.v0 = 23.5;
  return file;
}
const auto flat = [](int) { return std::vector<std::uint16_t>(64 * 48, 600); };

}  // namespace

TEST(RealSenseBagRecording, SyntheticHandsRoundTripInTheRecordedDepthUnits) {
  const test::TempDir dir("hv_bag");
  const SyntheticRecording hands(SyntheticRecordingOptions{});
  test::RealSenseBagTestFile file;
  file.camera = hands.camera();
  file.depthUnitsM = 0.0005f;  // half millimetres: the values must be scaled, not read as millimetres
  const double unitMm = 0.5;   // the float 0.0005f read to the nanometre
  file.write(dir.file("hands.bag"), 4, [&](int i) { return handRaw(hands, i, unitMm); });

  const auto recording = openRecording(dir.file("hands.bag"));
  ASSERT_EQ(recording->frameCount(), 4);
  EXPECT_EQ(recording->name(), "hands.bag");
  EXPECT_EQ(recording->jointLayout(), "");
  const CameraIntrinsics K = recording->intrinsics();
  EXPECT_EQ(K.width, hands.camera().width);
  EXPECT_EQ(K.height, hands.camera().height);
  EXPECT_DOUBLE_EQ(K.fx, hands.camera().fx);
  EXPECT_DOUBLE_EQ(K.fy, hands.camera().fy);
  EXPECT_DOUBLE_EQ(K.u0, hands.camera().u0);
  EXPECT_DOUBLE_EQ(K.v0, hands.camera().v0);
  for (int i : {3, 1, 0, 2, 3}) {
    const DepthFrame f = recording->frame(i);
    const std::vector<std::uint16_t> raw = handRaw(hands, i, unitMm);
    const DepthFrame truth = hands.frame(i);
    ASSERT_EQ(f.depthMm.size(), raw.size());
    size_t different = 0, measured = 0;
    double worst = 0;
    for (size_t k = 0; k < raw.size(); ++k) {
      different += f.depthMm[k] != static_cast<float>(raw[k] * unitMm);
      measured += raw[k] > 0;
      worst = std::max(worst, std::abs(double(f.depthMm[k]) - truth.depthMm[k]));
    }
    EXPECT_EQ(different, 0u) << "frame " << i;
    EXPECT_GT(measured, 1000u);
    EXPECT_LE(worst, unitMm / 2 + 1e-3);  // the synthetic depth, to the recorded precision
    EXPECT_NO_THROW(f.validate());
  }
  const auto* bag = dynamic_cast<const RealSenseBagRecording*>(recording.get());
  ASSERT_NE(bag, nullptr);
  EXPECT_NEAR(bag->depthUnitMm(), 0.5, 1e-6);
  EXPECT_EQ(bag->timestampUs(0), file.firstStampUs);
  EXPECT_EQ(bag->timestampUs(3), file.firstStampUs + 3 * file.frameIntervalUs);
  EXPECT_NE(bag->streamDescription().find("/device_0/sensor_0/Depth_0 (mono16 640x480"), std::string::npos)
      << bag->streamDescription();
  expectError([&] { recording->frame(4); }, "no frame 4");
}

TEST(RealSenseBagRecording, SixteenBitImagesOfEitherNameAndSubMillimetreUnits) {
  const test::TempDir dir("hv_bag_units");
  test::RealSenseBagTestFile file = smallBag();
  file.encoding = "16UC1";
  file.depthUnitsM = 0.0001f;  // a D405's tenth of a millimetre
  file.colourStream = false;
  file.write(dir.file("d405.bag"), 2, [](int i) { return std::vector<std::uint16_t>(64 * 48, 5000 + 10 * i); });
  const RealSenseBagRecording recording(dir.file("d405.bag"));
  EXPECT_NEAR(recording.frame(0).depthMm[100], 500, 1e-3);
  EXPECT_NEAR(recording.frame(1).depthMm[100], 501, 1e-3);
}

TEST(RealSenseBagRecording, MissingDepthUnitsAreOneMillimetreAndSaidSo) {
  const test::TempDir dir("hv_bag_nounits");
  test::RealSenseBagTestFile file = smallBag();
  file.depthUnitsM.reset();
  file.write(dir.file("old.bag"), 1, flat);
  std::vector<std::string> warnings;
  const Log::Sink previous = Log::setSink([&](LogLevel level, const std::string& m) {
    if (level == LogLevel::Warning) warnings.push_back(m);
  });
  const RealSenseBagRecording recording(dir.file("old.bag"));
  Log::setSink(previous);
  EXPECT_EQ(recording.frame(0).depthMm[0], 600);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(dir.file("old.bag") + ": records no depth units"), std::string::npos) << warnings[0];
}

TEST(RealSenseBagRecording, FramesReadFromSeveralThreadsAtOnce) {
  const test::TempDir dir("hv_bag_threads");
  const test::RealSenseBagTestFile file = smallBag();
  file.write(dir.file("t.bag"), 10, [](int i) { return std::vector<std::uint16_t>(64 * 48, 400 + 10 * i); });
  const RealSenseBagRecording recording(dir.file("t.bag"));
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 5; ++round)
        for (int i = (t + round) % 10; i < 10; i += 3) wrong[t] += recording.frame(i).depthMm[77] != 400 + 10 * i;
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

TEST(RealSenseBagRecording, BagsWithoutUsableDepthAreRefusedWithTheReason) {
  const test::TempDir dir("hv_bag_refused");

  test::RealSenseBagTestFile colourOnly = smallBag();
  colourOnly.depthStream = false;
  colourOnly.write(dir.file("colour.bag"), 3, flat);
  expectError([&] { openRecording(dir.file("colour.bag")); },
              dir.file("colour.bag") + ": holds no RealSense depth stream");
  expectError([&] { openRecording(dir.file("colour.bag")); }, "its image streams are Color");

  test::RealSenseBagTestFile zeroUnits = smallBag();
  zeroUnits.depthUnitsM = 0.0f;
  zeroUnits.write(dir.file("zero.bag"), 2, flat);
  expectError([&] { openRecording(dir.file("zero.bag")); }, dir.file("zero.bag") + ": the depth units");

  test::RealSenseBagTestFile noInfo = smallBag();
  noInfo.cameraInfo = false;
  noInfo.write(dir.file("noinfo.bag"), 2, flat);
  expectError([&] { openRecording(dir.file("noinfo.bag")); }, dir.file("noinfo.bag") + ": holds no camera info");

  test::RealSenseBagTestFile colourInTheDepthTopic = smallBag();
  colourInTheDepthTopic.encoding = "rgb8";
  colourInTheDepthTopic.write(dir.file("rgb.bag"), 2, flat);
  expectError([&] { openRecording(dir.file("rgb.bag")); }, "'rgb8', not 16-bit depth");

  std::ofstream(dir.file("text.bag")) << "not a bag at all";
  expectError([&] { openRecording(dir.file("text.bag")); }, dir.file("text.bag") + ": not a readable ROS bag");
}

// A bag cut short (RealSense Viewer killed while recording, a copy interrupted) is refused when it is opened.
TEST(RealSenseBagRecording, ATruncatedBagIsRefusedAtOpen) {
  const test::TempDir dir("hv_bag_truncated");
  const test::RealSenseBagTestFile file = smallBag();
  file.write(dir.file("whole.bag"), 8, flat);
  const std::string whole = test::readText(dir.file("whole.bag"));
  ASSERT_EQ(RealSenseBagRecording(dir.file("whole.bag")).frameCount(), 8);
  for (double keep : {0.95, 0.7, 0.4, 0.1, 0.001}) {
    const std::string cut = dir.file("cut.bag");
    std::ofstream(cut, std::ios::binary) << whole.substr(0, static_cast<size_t>(whole.size() * keep));
    try {
      RealSenseBagRecording recording(cut);
      FAIL() << "opened a bag cut to " << keep << " of its size, with " << recording.frameCount() << " frames";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(cut + ": ", 0), 0u) << e.what();
    }
  }
}

// librosbag allocates the length a record claims before reading it (the fuzzer's first finding: a
// connection record claiming 2.3 GB): such a length is refused before the bag is handed to it.
TEST(RealSenseBagRecording, AnOutsizedRecordLengthIsRefusedBeforeLibrosbagAllocatesIt) {
  const test::TempDir dir("hv_bag_lengths");
  const test::RealSenseBagTestFile file = smallBag();
  file.write(dir.file("whole.bag"), 2, flat);
  std::string bytes = test::readText(dir.file("whole.bag"));
  // The first record after the file header's: its header length is the first 4 bytes.
  const auto u32 = [&](size_t at) {
    return std::uint32_t(std::uint8_t(bytes[at])) | std::uint32_t(std::uint8_t(bytes[at + 1])) << 8 |
           std::uint32_t(std::uint8_t(bytes[at + 2])) << 16 | std::uint32_t(std::uint8_t(bytes[at + 3])) << 24;
  };
  const size_t header = 13, second = header + 8 + u32(header) + u32(header + 4 + u32(header));
  ASSERT_LT(second + 4, bytes.size());
  const std::uint32_t claimed = 2315255808u;
  for (int i = 0; i < 4; ++i) bytes[second + i] = static_cast<char>((claimed >> (8 * i)) & 0xFF);
  std::ofstream(dir.file("outsized.bag"), std::ios::binary) << bytes;
  expectError([&] { RealSenseBagRecording(dir.file("outsized.bag")); },
              dir.file("outsized.bag") + ": damaged (a record header of 2315255808 bytes)");
}
