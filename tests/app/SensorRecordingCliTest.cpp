// The command line on sensor recordings: `handview info` names the stream, the frames, the intrinsics and
// the timestamps of a RealSense .bag and an Azure Kinect .mkv, and `handview analyze` runs on both (without
// labels its default locator is the automatic one).
#include "../core/TestData.h"
#include "../io/AzureKinectTestFile.h"
#include "../io/RealSenseBagTestFile.h"
#include "CliRun.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/SyntheticRecording.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using Result = hv::test::CliResult;
Result run(const std::string& args) { return hv::test::runCli(args); }

// Two synthetic hand frames in each sensor's layout.
struct SensorFiles {
  hv::test::TempDir dir{"hv_cli_sensors"};
  std::string mkv = dir.file("hands.mkv"), bag = dir.file("hands.bag");
  SensorFiles() {
    const hv::SyntheticRecording hands(hv::SyntheticRecordingOptions{});
    hv::test::AzureKinectTestFile kinect;
    hv::test::AzureKinectLens lens;
    lens.fx = lens.fy = 504.0 / 1024;
    kinect.calibrationJson = hv::test::azureKinectCalibrationJson(lens);
    kinect.write(mkv, 2, [&](int i) {
      const hv::DepthFrame f = hands.frame(i);
      std::vector<std::uint16_t> mm(640 * 576, 0);
      for (int v = 0; v < f.height(); ++v)
        for (int u = 0; u < f.width(); ++u)
          mm[static_cast<size_t>(v + 48) * 640 + u] = static_cast<std::uint16_t>(std::lround(f.at(u, v)));
      return mm;
    });
    hv::test::RealSenseBagTestFile realsense;
    realsense.camera = hands.camera();
    realsense.write(bag, 2, [&](int i) {
      const hv::DepthFrame f = hands.frame(i);
      std::vector<std::uint16_t> mm(f.depthMm.size());
      for (size_t k = 0; k < mm.size(); ++k) mm[k] = static_cast<std::uint16_t>(std::lround(f.depthMm[k]));
      return mm;
    });
  }
};

}  // namespace

TEST(SensorRecordingCli, InfoNamesTheStreamFramesIntrinsicsAndTimestamps) {
  const SensorFiles files;
  const Result kinect = run("info " + files.mkv);
  ASSERT_EQ(kinect.code, 0) << kinect.output;
  EXPECT_NE(kinect.output.find("recording hands.mkv: 2 frames, 640x576, fx 504"), std::string::npos) << kinect.output;
  EXPECT_NE(kinect.output.find("stream      DEPTH track, NFOV_UNBINNED 640x576, b16g"), std::string::npos)
      << kinect.output;
  EXPECT_NE(kinect.output.find("timestamps  200011 to 233011 us"), std::string::npos) << kinect.output;

  const Result bag = run("info " + files.bag + " --json");
  ASSERT_EQ(bag.code, 0) << bag.output;
  const hv::Json parsed = hv::Json::parse(bag.output);
  EXPECT_EQ(parsed.at("frames").get<int>(), 2);
  EXPECT_EQ(parsed.at("width").get<int>(), 640);
  EXPECT_EQ(parsed.at("stream").get<std::string>().rfind("/device_0/sensor_0/Depth_0 (mono16 640x480", 0), 0u);
  const hv::test::RealSenseBagTestFile defaults;
  EXPECT_EQ(parsed.at("timestamps_us").at(0).get<std::int64_t>(), defaults.firstStampUs);
  EXPECT_EQ(parsed.at("timestamps_us").at(1).get<std::int64_t>(), defaults.firstStampUs + defaults.frameIntervalUs);
}

TEST(SensorRecordingCli, AnalyzeRunsOnBothWithoutLabels) {
  const SensorFiles files;
  hv::ModelBundleInfo info;
  info.name = "cli-sensor-test";
  info.backbone = "resnet18-tiny";
  const std::string model = files.dir.file("bundle");
  hv::ModelBundle::createRandom(info, 5)->save(model);
  for (const std::string& recording : {files.mkv, files.bag}) {
    const std::string out = recording + ".json";
    const Result r = run("analyze " + recording + " --model " + model + " --device cpu --views 3 --quiet --out " + out);
    ASSERT_EQ(r.code, 0) << recording << ": " << r.output;
    const hv::Json results = hv::Json::parse(hv::test::readText(out));
    EXPECT_EQ(results.at("frames").size(), 2u) << recording;
  }
}

TEST(SensorRecordingCli, AColourOnlyBagFailsNamingTheFile) {
  const hv::test::TempDir dir("hv_cli_colour_bag");
  hv::test::RealSenseBagTestFile colour;
  colour.camera.width = 8, colour.camera.height = 6, colour.camera.fx = colour.camera.fy = 10;
  colour.depthStream = false;
  colour.write(dir.file("colour.bag"), 2, [](int) { return std::vector<std::uint16_t>(48, 0); });
  const Result r = run("info " + dir.file("colour.bag"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find(dir.file("colour.bag") + ": holds no RealSense depth stream"), std::string::npos) << r.output;
}
