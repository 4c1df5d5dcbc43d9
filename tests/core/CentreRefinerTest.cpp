// The learned centre refinement (issue 29): its input crop, its file in the model bundle, and that its
// training stage learns (the held-out centre gets closer to the ground truth's than the depth locator's).
#include "TestData.h"
#include "hv/core/CentreRefiner.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"

#include <gtest/gtest.h>
#include <fstream>
#include <sstream>

using namespace hv;

namespace {

DepthFrame wall(float depthMm) {
  DepthFrame f;
  f.intrinsics = CameraIntrinsics::preset(Dataset::Nyu);
  f.depthMm.assign(static_cast<size_t>(f.intrinsics.width) * f.intrinsics.height, depthMm);
  return f;
}

}  // namespace

TEST(CentreRefiner, InputIsDepthAroundTheCentreOverHalfTheCube) {
  const DepthFrame same = wall(500);
  for (float v : CentreRefiner::input(same, {320, 240, 500}, 300)) EXPECT_EQ(v, 0.0f);
  const auto nearer = CentreRefiner::input(wall(425), {320, 240, 500}, 300);
  EXPECT_NEAR(nearer[100], -0.5, 1e-6);  // 75 mm in front of the centre: half of half the cube
  for (float v : CentreRefiner::input(wall(0), {320, 240, 500}, 300)) EXPECT_EQ(v, 1.0f);  // no depth: background
  // At the image's left border the crop's left half lies outside: background there, the wall elsewhere.
  const auto edge = CentreRefiner::input(same, {0, 240, 500}, 300);
  const int n = CentreRefiner::kInputSize, row = n / 2;
  EXPECT_EQ(edge[static_cast<size_t>(row * n)], 1.0f);
  EXPECT_EQ(edge[static_cast<size_t>(row * n + n - 1)], 0.0f);
}

TEST(CentreRefiner, BundleKeepsItAndBundlesWithoutOneHaveNone) {
  const test::TempDir dir("hv_centre_bundle");
  ModelBundleInfo info;
  info.backbone = "resnet18-tiny";
  info.jointLayout = JointLayout::handView21().name;
  const auto bundle = ModelBundle::createRandom(info, 2);
  EXPECT_EQ(bundle->centreRefiner(), nullptr);
  bundle->save(dir.file("plain"));
  EXPECT_EQ(ModelBundle::load(dir.file("plain"))->centreRefiner(), nullptr);

  const auto refiner = CentreRefiner::createRandom(308, 3, 9);
  EXPECT_LT(refiner->parameterCount(), 200000);  // a few hundred KB in F16
  bundle->setCentreRefiner(refiner);
  bundle->save(dir.file("with"));
  std::ifstream manifest(FileSystem::join(dir.file("with"), "model.json"));
  std::stringstream text;
  text << manifest.rdbuf();
  EXPECT_EQ(parseJson(text.str(), "model.json").at("networks").at("centre").get<std::string>(), "centre.safetensors");
  EXPECT_LT(FileSystem::fileSize(FileSystem::join(dir.file("with"), "centre.safetensors")), 500u * 1024);
  const auto loaded = ModelBundle::load(dir.file("with"))->centreRefiner();
  ASSERT_NE(loaded, nullptr);
  EXPECT_EQ(loaded->cubeMm(), 308);
  EXPECT_EQ(loaded->iterations(), 3);
  // The same network after the F16 round trip: the same offsets to F16's precision.
  std::vector<float> inputs;
  for (float d : {450.0f, 520.0f}) {
    const auto in = CentreRefiner::input(wall(d), {300, 250, 500}, 308);
    inputs.insert(inputs.end(), in.begin(), in.end());
  }
  const Eigen::MatrixX3d a = refiner->offsetsMm(inputs, 2), b = loaded->offsetsMm(inputs, 2);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 0.05 * std::max(1.0, a.cwiseAbs().maxCoeff()));

  // A bundle naming a centre file that is not there is refused naming it.
  FileSystem::remove(FileSystem::join(dir.file("with"), "centre.safetensors"));
  try {
    ModelBundle::load(dir.file("with"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("centre.safetensors"), std::string::npos) << e.what();
  }
}

TEST(CentreRefiner, TrainingBringsHeldOutCentresCloser) {
  CentreTrainingOptions o;
  o.frames = 120;
  o.cropsPerFrame = 6;
  o.steps = 400;
  o.batch = 32;
  o.heldOutFrames = 24;
  o.clutter = "torso,holes";
  const test::TempDir dir("hv_centre_train");
  o.logPath = dir.file("log.csv");
  const CentreTrainingResult r = trainCentreRefiner(o);
  EXPECT_EQ(r.steps, 400);
  EXPECT_GT(r.trainingCrops, 600);
  ASSERT_GT(r.heldOutFrames - r.heldOutFailures, 12);
  // From random offsets of up to 100 mm the refinement must get nearer than where it starts.
  EXPECT_LT(r.refinedMedianMm, r.coarseMedianMm)
      << "depth " << r.coarseMedianMm << " mm, refined " << r.refinedMedianMm;
  EXPECT_TRUE(FileSystem::exists(o.logPath));
}
