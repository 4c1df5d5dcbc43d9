// The trainer on the CPU with the tiny backbone: it learns, it resumes exactly, the student distills.
#include "TestData.h"

#include "SafetensorsFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/core/Trainer.h"
#include "nn/ModelNetworks.h"
#include "nn/ModuleWeights.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <fstream>
#include <iostream>
#include <sstream>

namespace hv {
namespace {

ModelBundleInfo tinyInfo() {
  ModelBundleInfo info;
  info.name = "tiny";
  info.jointLayout = JointLayout::handView21().name;
  info.backbone = "resnet18-tiny";
  info.hasStudent = false;
  return info;
}

const TrainingSet& frames() {
  static const TrainingSet set = [] {
    SyntheticRecordingOptions o;
    o.frames = 4;
    o.seed = 7;
    return TrainingSet::fromSynthetic(SyntheticRecording(o), Eigen::Vector3d::Constant(280), 0, 4);
  }();
  return set;
}

TrainingOptions cpuOptions(int steps) {
  TrainingOptions o;
  o.steps = steps;
  o.batchFrames = 1;
  o.dropout = 0;
  o.evalEvery = 0;
  o.checkpointEvery = 0;
  o.device = Device::Cpu;
  return o;
}

std::vector<std::pair<std::string, torch::Tensor>> weights(const ModelBundle& bundle) {
  auto w = nn::moduleState(*bundle.networks().a2j, "a2j.");
  for (auto& t : nn::moduleState(*bundle.networks().teacher, "conf.")) w.push_back(t);
  return w;
}

TEST(Trainer, OverfitsOneFixedFrame) {
  ASSERT_EQ(frames().size(), 4u);
  test::TempDir dir("hv_trainer_overfit");
  TrainingOptions o = cpuOptions(30);
  o.learningRate = 1e-3;
  Trainer trainer(ModelBundle::createRandom(tinyInfo(), 1), o, dir.path());
  const double first = trainer.trainStep(frames(), {0}).loss;
  double last = first;
  for (int i = 1; i < 30; ++i) last = trainer.trainStep(frames(), {0}).loss;
  EXPECT_LT(last, 0.5 * first) << "first " << first << ", last " << last;
  EXPECT_EQ(trainer.step(), 30);
}

TEST(Trainer, ResumedRunContinuesFromTheSameStepAndOptimizerState) {
  test::TempDir straightDir("hv_trainer_straight"), resumedDir("hv_trainer_resumed");
  auto straight = ModelBundle::createRandom(tinyInfo(), 3);
  Trainer(straight, cpuOptions(4), straightDir.path()).run(frames(), nullptr);

  auto firstHalf = ModelBundle::createRandom(tinyInfo(), 3);
  Trainer(firstHalf, cpuOptions(2), resumedDir.path()).run(frames(), nullptr);
  auto resumed = ModelBundle::createRandom(tinyInfo(), 99);  // other initial weights: the checkpoint must replace them
  Trainer trainer(resumed, cpuOptions(4), resumedDir.path());
  EXPECT_EQ(trainer.resume(), 2);
  trainer.run(frames(), nullptr);
  EXPECT_EQ(trainer.step(), 4);

  const auto a = weights(*straight), b = weights(*resumed);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!a[i].second.is_floating_point()) {
      EXPECT_TRUE(torch::equal(a[i].second, b[i].second)) << a[i].first;
      continue;
    }
    worst = std::max(worst, (a[i].second - b[i].second).abs().max().item<double>());
  }
  EXPECT_LT(worst, 1e-6);
  // The log holds each step once, the resumed half after the first.
  std::ifstream log(FileSystem::join(resumedDir.path(), "training_log.csv"));
  std::string line;
  std::vector<std::string> steps;
  while (std::getline(log, line)) steps.push_back(line.substr(0, line.find(',')));
  EXPECT_EQ(steps, (std::vector<std::string>{"step", "1", "2", "3", "4"}));
}

TEST(Trainer, ResumeRefusesACheckpointOfTheOtherStage) {
  test::TempDir dir("hv_trainer_stage");
  auto bundle = ModelBundle::createRandom(tinyInfo(), 3);
  Trainer(bundle, cpuOptions(1), dir.path()).run(frames(), nullptr);
  bundle->addRandomStudent(5);
  TrainingOptions o = cpuOptions(1);
  o.stage = TrainingStage::Student;
  Trainer student(bundle, o, dir.path());
  try {
    student.resume();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("teacher stage"), std::string::npos) << e.what();
  }
}

TEST(Trainer, StudentLearnsTheFrozenTeachersLogits) {
  test::TempDir dir("hv_trainer_student");
  auto bundle = ModelBundle::createRandom(tinyInfo(), 4);
  bundle->addRandomStudent(6);
  const torch::Tensor teacherBefore = nn::moduleState(*bundle->networks().teacher, "").front().second.clone();
  TrainingOptions o = cpuOptions(12);
  o.stage = TrainingStage::Student;
  o.batchFrames = 2;
  o.learningRate = 1e-3;
  Trainer trainer(bundle, o, dir.path());
  const double first = trainer.trainStep(frames(), {0, 1}).loss;
  double last = first;
  for (int i = 1; i < 12; ++i) last = trainer.trainStep(frames(), {0, 1}).loss;
  EXPECT_LT(last, 0.5 * first) << "first " << first << ", last " << last;
  EXPECT_TRUE(torch::equal(teacherBefore, nn::moduleState(*bundle->networks().teacher, "").front().second));
  const HeldOutErrors e = trainer.evaluate(frames(), 4);
  EXPECT_EQ(e.frames, 4);
  EXPECT_TRUE(std::isfinite(e.lightMm));
  EXPECT_GT(e.selectMm, 0);
}

TEST(Trainer, WritesALoadableBundleThatSaysHowItWasTrained) {
  test::TempDir dir("hv_trainer_bundle");
  auto bundle = ModelBundle::createRandom(tinyInfo(), 8);
  TrainingOptions o = cpuOptions(2);
  o.evalEvery = 1;
  o.evalFrames = 2;
  Trainer(bundle, o, dir.path()).run(frames(), &frames());
  const auto loaded = ModelBundle::load(dir.path());
  EXPECT_FALSE(loaded->info().randomWeights);
  EXPECT_EQ(loaded->info().source.at("teacher").at("steps").get<std::int64_t>(), 2);
  EXPECT_TRUE(loaded->info().metrics.contains("heldout_select3_mm"));
}

// keepBest ships the weights of the lowest held-out SELECT-3 in the log, not the last step's.
TEST(Trainer, KeepBestShipsTheBestHeldOutEvaluation) {
  test::TempDir dir("hv_trainer_best");
  auto bundle = ModelBundle::createRandom(tinyInfo(), 12);
  TrainingOptions o = cpuOptions(6);
  o.learningRate = 0.03;  // far too large: the held-out error blows up after the first steps
  o.evalEvery = 1;
  o.evalFrames = 2;
  o.keepBest = true;
  const TrainingSet heldOut = [] {
    SyntheticRecordingOptions h;
    h.frames = 2;
    h.seed = 99;
    return TrainingSet::fromSynthetic(SyntheticRecording(h), Eigen::Vector3d::Constant(280), 0, 2);
  }();
  ASSERT_EQ(heldOut.size(), 2u);
  Trainer trainer(bundle, o, dir.path());
  trainer.run(frames(), &heldOut);

  std::ifstream log(dir.file("training_log.csv"));
  std::string line;
  std::getline(log, line);  // header; heldout_select_mm is the 10th column
  int bestStep = -1;
  double bestMm = 1e300;
  while (std::getline(log, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 10u) << line;
    if (std::stod(cells[9]) < bestMm) bestMm = std::stod(cells[9]), bestStep = std::stoi(cells[0]);
  }
  ASSERT_GE(bestStep, 1);
  const SafetensorsFile best = SafetensorsFile::read(dir.file("best.safetensors"));
  EXPECT_EQ(best.metadata().at("step"), std::to_string(bestStep));
  bool sameAsBest = true, sameAsLast = true;
  const SafetensorsFile last = SafetensorsFile::read(dir.file("checkpoint.safetensors"));
  auto trained = nn::moduleState(*trainer.bundle().networks().a2j, nn::ModelNetworks::kA2JPrefix);
  for (auto& t : nn::moduleState(*trainer.bundle().networks().teacher, nn::ModelNetworks::kTeacherPrefix))
    trained.push_back(t);
  ASSERT_EQ(trained.size(), best.tensors().size());
  for (const auto& [name, t] : trained) {
    sameAsBest = sameAsBest && torch::equal(t, best.tensors().at(name));
    sameAsLast = sameAsLast && torch::equal(t, last.tensors().at(name));
  }
  EXPECT_TRUE(sameAsBest) << "the trained networks are not the best evaluation's weights";
  EXPECT_LT(bestStep, 6);  // so the weights shipped are an earlier step's, not the last one's
  EXPECT_FALSE(sameAsLast);
  const auto loaded = ModelBundle::load(dir.path());
  EXPECT_EQ(loaded->info().metrics.at("heldout_best_step").get<std::int64_t>(), bestStep);
  EXPECT_NEAR(loaded->info().metrics.at("heldout_select3_mm").get<double>(), bestMm, 1e-4 * bestMm);
  std::cout << "keep-best: step " << bestStep << " of 6, " << bestMm << " mm\n";
}

TEST(Trainer, RejectsFramesOfAnotherLayout) {
  test::TempDir dir("hv_trainer_layout");
  ModelBundleInfo info = tinyInfo();
  info.jointLayout = JointLayout::nyu14().name;
  Trainer trainer(ModelBundle::createRandom(info, 1), cpuOptions(1), dir.path());
  EXPECT_THROW(trainer.run(frames(), nullptr), Error);
}

// Centre jitter moves each crop's centre by a fixed, bounded offset per frame; the joints stay the truth's.
TEST(TrainingSet, CentreJitterMovesCropsWithinItsRadius) {
  SyntheticRecordingOptions o;
  o.frames = 4;
  o.seed = 7;
  const SyntheticRecording recording(o);
  const TrainingSet jittered = TrainingSet::fromSynthetic(recording, Eigen::Vector3d::Constant(280), 0, 4, 15);
  const TrainingSet again = TrainingSet::fromSynthetic(recording, Eigen::Vector3d::Constant(280), 0, 4, 15);
  ASSERT_EQ(jittered.size(), frames().size());
  double largest = 0;
  for (size_t i = 0; i < jittered.size(); ++i) {
    const Eigen::Vector3d moved = jittered[i].crop.centreXyzMm - frames()[i].crop.centreXyzMm;
    EXPECT_LE(moved.norm(), 15 + 1e-6) << i;
    EXPECT_LT((moved - TrainingSet::centreJitter(static_cast<int>(i), 15)).norm(), 1e-6) << i;
    largest = std::max(largest, moved.norm());
    EXPECT_EQ(jittered[i].crop.depthMm, again[i].crop.depthMm) << "not reproducible";
    EXPECT_TRUE(jittered[i].xyzMm == frames()[i].xyzMm);
  }
  EXPECT_GT(largest, 1.0);
  EXPECT_TRUE(TrainingSet::centreJitter(3, 0).isZero());
}

}  // namespace
}  // namespace hv
