// Per-frame centre files in V2V-PoseNet's published format (issue 29): parsing, the strict refusals that
// name the file and the line, the world -> pixel mapping, and `--locator file:PATH` in the analyzer.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/io/CentreFile.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace hv;

namespace {

std::string errorOf(const std::string& text, int frames) {
  try {
    CentreFile::parse(text, "centres.txt", frames);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// V2V-PoseNet's pixel2world: the image centre as principal point, y up.
Eigen::Vector3d v2vWorld(const Eigen::Vector3d& uvd, const CameraIntrinsics& K) {
  return {(uvd.x() - K.width / 2.0) * uvd.z() / K.fx, (K.height / 2.0 - uvd.y()) * uvd.z() / K.fy, uvd.z()};
}

}  // namespace

TEST(CentreFile, ReadsCentresAndInvalidLines) {
  const CentreFile f = CentreFile::parse("-12.5 30.25 612.0\ninvalid\r\n1 2 3\n\n", "centres.txt", 3);
  ASSERT_EQ(f.lines(), 3);
  ASSERT_TRUE(f.worldMm(0));
  EXPECT_TRUE(f.worldMm(0)->isApprox(Eigen::Vector3d(-12.5, 30.25, 612)));
  EXPECT_FALSE(f.worldMm(1));
  EXPECT_FALSE(f.uvd(1, CameraIntrinsics::preset(Dataset::Nyu)));
  EXPECT_TRUE(f.worldMm(2)->isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(CentreFile, BadLinesAreRefusedNamingTheFileAndLine) {
  EXPECT_NE(errorOf("1 2 3\n4 5\n", 2).find("centres.txt:2:"), std::string::npos) << errorOf("1 2 3\n4 5\n", 2);
  EXPECT_NE(errorOf("1 2 3\n1 2 3\n1 2 x\n", 3).find("centres.txt:3:"), std::string::npos);
  EXPECT_NE(errorOf("1 2 3 4\n", 1).find("centres.txt:1:"), std::string::npos);
  EXPECT_NE(errorOf("1 2 -3\n", 1).find("centres.txt:1:"), std::string::npos);  // behind the camera
  EXPECT_NE(errorOf("1 2 nan\n", 1).find("centres.txt:1:"), std::string::npos);
  EXPECT_NE(errorOf("1 2 3\n\n4 5 6\n", 2).find("centres.txt:2: empty line"), std::string::npos);
  const std::string few = errorOf("1 2 3\ninvalid\n", 3);
  EXPECT_NE(few.find("centres.txt: has 2 centre lines, but the recording has 3 frames"), std::string::npos) << few;
  try {
    CentreFile::read("/nonexistent/centres.txt", 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/centres.txt"), std::string::npos);
  }
}

TEST(CentreFile, MapsWorldToPixelsAsV2VPoseNetDoes) {
  for (Dataset d : {Dataset::Nyu, Dataset::Icvl, Dataset::Msra}) {
    const CameraIntrinsics K = CameraIntrinsics::preset(d);
    const Eigen::Vector3d uvd(K.width * 0.3, K.height * 0.7, 480);
    std::ostringstream line;
    line << std::setprecision(17) << v2vWorld(uvd, K).transpose() << "\n";
    const auto back = CentreFile::parse(line.str(), "c.txt", 1).uvd(0, K);
    ASSERT_TRUE(back);
    EXPECT_LT((*back - uvd).norm(), 1e-9) << datasetName(d);
    // y is up in V2V-PoseNet's world: a centre above the image centre has a positive y.
    EXPECT_LT(CentreFile::parse("0 50 500\n", "c.txt", 1).uvd(0, K)->y(), K.height / 2.0);
  }
}

TEST(CentreFile, AnalyzerCentresOnTheFileAndReportsTheTruth) {
  ModelBundleInfo info;
  info.backbone = "resnet18-tiny";
  info.jointLayout = JointLayout::handView21().name;
  const auto bundle = ModelBundle::createRandom(info, 3);
  const Pipeline pipeline(bundle);
  const auto recording = openRecording("synth:1000003:4");
  const test::TempDir dir("hv_centre_file");
  // The ground-truth rule's centres, 20 mm to the right, written as V2V-PoseNet writes them; frame 2 invalid.
  std::vector<Eigen::Vector3d> truth;
  {
    std::ofstream out(dir.file("centres.txt"));
    out << std::setprecision(17);
    for (int i = 0; i < 4; ++i) {
      const DepthFrame f = recording->frame(i);
      truth.push_back(HandLocator::fromGroundTruth(f, JointLayout::handView21()));
      const Eigen::Vector3d shifted =
          f.intrinsics.xyzToUvd(f.intrinsics.uvdToXyz(truth.back()) + Eigen::Vector3d(20, 0, 0));
      if (i == 2)
        out << "invalid\n";
      else
        out << v2vWorld(shifted, f.intrinsics).transpose() << "\n";
    }
  }
  RecordingAnalyzerOptions options;
  options.selection.selector = Selector::Uniform;
  options.selection.views = 1;
  options.setLocator("file:" + dir.file("centres.txt"));
  EXPECT_EQ(options.locator, LocatorMode::File);
  RecordingAnalyzer analyzer(pipeline, *recording, options);
  EXPECT_EQ(analyzer.header().options.at("locator").get<std::string>(), "file:" + dir.file("centres.txt"));
  for (int i = 0; i < 4; ++i) {
    const FrameResult r = analyzer.analyze(i);
    ASSERT_TRUE(r.truthCentreUvd);
    EXPECT_LT((*r.truthCentreUvd - truth[static_cast<size_t>(i)]).norm(), 1e-9);
    if (i == 2) {
      EXPECT_NE(r.error.find("centres.txt:3 says invalid"), std::string::npos) << r.error;
      continue;
    }
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.centreBy, "file");
    const CameraIntrinsics K = recording->intrinsics();
    EXPECT_NEAR((K.uvdToXyz(r.centreUvd) - K.uvdToXyz(*r.truthCentreUvd)).norm(), 20, 1e-6);
  }

  // Too few lines: refused when the analyzer opens the file, not at the first frame beyond it.
  {
    std::ofstream out(dir.file("short.txt"));
    out << "1 2 500\n";
  }
  options.setLocator("file:" + dir.file("short.txt"));
  try {
    RecordingAnalyzer refused(pipeline, *recording, options);
    FAIL() << "a centre file with 1 line was accepted for 4 frames";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("short.txt: has 1 centre lines"), std::string::npos) << e.what();
  }
  EXPECT_THROW(options.setLocator("file:"), Error);
  EXPECT_THROW(options.setLocator("magic"), Error);
}
