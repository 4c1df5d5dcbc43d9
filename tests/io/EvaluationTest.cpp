// The evaluation protocol against the published numbers, and the UVD text format's bad input.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/Evaluation.h"
#include "hv/core/FileSystem.h"
#include "hv/io/RecordingSource.h"
#include "hv/io/UvdResultFile.h"
#include "hv/io/UvdResultScoring.h"

#include <gtest/gtest.h>
#include <fstream>
#include <map>
#include <sstream>

using namespace hv;

namespace {

struct Published {
  double mean;
  double success[4];  // % at 10, 20, 30, 40 mm
};

// The reference table of shared/spec/evaluation.md §6 for one dataset ("NYU" or "ICVL").
std::map<std::string, Published> publishedTable(const std::string& dataset) {
  std::istringstream spec(test::readText(std::string(HV_SHARED_DIR) + "/spec/evaluation.md"));
  std::map<std::string, Published> table;
  std::string line;
  bool inside = false;
  while (std::getline(spec, line)) {
    if (line.rfind("| " + dataset + " method", 0) == 0) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| ", 0) != 0) break;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(cell.substr(1, cell.size() - 2));
    Published p{std::stod(cells[1]),
                {std::stod(cells[2]), std::stod(cells[3]), std::stod(cells[4]), std::stod(cells[5])}};
    table[cells[0]] = p;
  }
  return table;
}

// Which file of shared/data/eval holds which method's predictions.
std::string predictionFile(const std::string& method, const std::string& dataset) {
  static const std::map<std::string, std::string> pattern = {
      {"V2V-PoseNet", "CVPR18_%_V2V_PoseNet.txt"},   {"Point-to-Point", "ECCV18_%_Point-to-Point.txt"},
      {"CrossInfoNet", "CVPR19_%_CrossInfoNet.txt"}, {"DenseReg", "CVPR18_%_denseReg.txt"},
      {"HandPointNet", "CVPR18_%_HandPointNet.txt"}, {"DeepPrior++", "ICCVW17_%_DeepPrior++.txt"}};
  std::string name = pattern.at(method);
  name.replace(name.find('%'), 1, dataset);
  return std::string(HV_SHARED_DIR) + "/data/eval/" + name;
}

void checkDataset(const std::string& dataset, Dataset id, const std::string& gtFile, int joints, int frames) {
  const auto table = publishedTable(dataset);
  ASSERT_GE(table.size(), 5u) << dataset;
  const CameraIntrinsics K = Evaluation::toolkitIntrinsics(id);
  const auto gt = Evaluation::toXyz(UvdResultFile::read(std::string(HV_SHARED_DIR) + "/data/eval/" + gtFile), K);
  ASSERT_EQ(static_cast<int>(gt.size()), frames);
  ASSERT_EQ(gt[0].rows(), joints);
  for (const auto& [method, published] : table) {
    const auto pred = Evaluation::toXyz(UvdResultFile::read(predictionFile(method, dataset), joints), K);
    const MethodEvaluation e = Evaluation::evaluate(method, gt, pred);
    std::cout << dataset << " " << method << ": mean " << e.meanErrorMm << " mm (published " << published.mean
              << "), S@10/20/30/40 " << 100 * e.successRate(10) << " " << 100 * e.successRate(20) << " "
              << 100 * e.successRate(30) << " " << 100 * e.successRate(40) << " %\n";
    EXPECT_NEAR(e.meanErrorMm, published.mean, 0.001) << method;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(100 * e.successRate(10 * (k + 1)), published.success[k], 0.1) << method;
    EXPECT_EQ(e.successCurve.size(), 85u);
    EXPECT_DOUBLE_EQ(e.successCurve[20], e.successRate(20));
  }
}

}  // namespace

TEST(Evaluation, ReproducesThePublishedNyuNumbers) {
  checkDataset("NYU", Dataset::Nyu, "nyu_test_groundtruth_label.txt", 14, 8252);
}

TEST(Evaluation, ReproducesThePublishedIcvlNumbers) {
  checkDataset("ICVL", Dataset::Icvl, "icvl_test_groundtruth_label.txt", 16, 1596);
  // ICVL's native label files (name + 48 numbers) hold the same ground truth.
  auto seq1 = UvdResultFile::read(std::string(HV_SHARED_DIR) + "/data/eval/test_seq_1.txt", 16, true);
  const auto seq2 = UvdResultFile::read(std::string(HV_SHARED_DIR) + "/data/eval/test_seq_2.txt", 16, true);
  seq1.insert(seq1.end(), seq2.begin(), seq2.end());
  const auto all = UvdResultFile::read(std::string(HV_SHARED_DIR) + "/data/eval/icvl_test_groundtruth_label.txt");
  ASSERT_EQ(seq1.size(), all.size());
  EXPECT_LT((seq1[1000] - all[1000]).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Evaluation, SelfIsZeroAndCountsMustMatch) {
  std::vector<Eigen::MatrixX3d> a(3, Eigen::MatrixX3d::Random(14, 3));
  const MethodEvaluation self = Evaluation::evaluate("self", a, a);
  EXPECT_EQ(self.meanErrorMm, 0);
  EXPECT_EQ(self.successRate(0), 1.0);  // inclusive threshold
  auto shorter = a;
  shorter.pop_back();
  EXPECT_THROW(Evaluation::evaluate("short", a, shorter), Error);
}

TEST(UvdResultFile, RoundTripAndBadLines) {
  const test::TempDir temp("hv_uvd");
  const std::string& dir = temp.path();
  std::vector<Eigen::MatrixX3d> frames(2, Eigen::MatrixX3d::Constant(14, 3, 123.4567));
  UvdResultFile::write(FileSystem::join(dir, "a.txt"), frames);
  const auto back = UvdResultFile::read(FileSystem::join(dir, "a.txt"), 14);
  EXPECT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[1](13, 2), 123.457, 1e-9);
  auto expectError = [&](const std::string& name, const std::string& text, const std::string& words) {
    std::ofstream(FileSystem::join(dir, name)) << text;
    try {
      UvdResultFile::read(FileSystem::join(dir, name), 2);
      FAIL() << name;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError("count.txt", "1 2 3 4 5 6\n1 2 3 4 5\n", ":2: 5 values, expected 6");
  expectError("nan.txt", "1 2 3 4 nan 6\n", "NaN or infinite");
  expectError("word.txt", "1 2 3 4 x 6\n", "'x' is not a number");
  expectError("empty.txt", "", "no frames");
  EXPECT_THROW(UvdResultFile::read(FileSystem::join(dir, "missing.txt")), Error);
}

// Another method's UVD file against a recording's ground truth: the community's protocol, errors in mm.
TEST(UvdResultScoring, ScoresAgainstTheRecordingsGroundTruthAndRefusesMisfits) {
  const test::TempDir temp("hv_uvd_scoring");
  const std::unique_ptr<RecordingSource> recording = openRecording("synth:11:4");
  std::vector<Eigen::MatrixX3d> shifted, perfect;
  for (int i = 0; i < recording->frameCount(); ++i) {
    const DepthFrame frame = recording->frame(i);
    Eigen::MatrixX3d uvd(frame.groundTruthXyzMm->rows(), 3), exact(frame.groundTruthXyzMm->rows(), 3);
    for (Eigen::Index j = 0; j < uvd.rows(); ++j) {
      const Eigen::Vector3d xyz = frame.groundTruthXyzMm->row(j).transpose();
      exact.row(j) = frame.intrinsics.xyzToUvd(xyz).transpose();
      // Frame i's joints 2 i mm off along z (depth), so that frame i's error is 2 i mm.
      uvd.row(j) = frame.intrinsics.xyzToUvd(xyz + Eigen::Vector3d(0, 0, 2.0 * i)).transpose();
    }
    shifted.push_back(uvd);
    perfect.push_back(exact);
  }
  const std::string path = FileSystem::join(temp.path(), "other-method.txt");
  UvdResultFile::write(path, shifted);
  const MethodEvaluation scored = UvdResultScoring::score(path, *recording);
  EXPECT_EQ(scored.name, "other-method");
  EXPECT_EQ(scored.frames, 4);
  ASSERT_EQ(scored.frameMeanErrorMm.size(), 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(scored.frameMeanErrorMm[static_cast<size_t>(i)], 2.0 * i, 0.01);  // 3 decimals in UVD
  EXPECT_NEAR(scored.meanErrorMm, 3.0, 0.01);

  const std::string shortPath = FileSystem::join(temp.path(), "short.txt");
  UvdResultFile::write(shortPath, {perfect[0]});
  try {
    UvdResultScoring::score(shortPath, *recording);
    FAIL() << "one line for four frames was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("short.txt: 1 lines, the recording has 4 frames"), std::string::npos)
        << e.what();
  }
  std::vector<Eigen::MatrixX3d> fewer;
  for (const Eigen::MatrixX3d& m : perfect) fewer.push_back(m.topRows(14));
  const std::string fewerPath = FileSystem::join(temp.path(), "fewer.txt");
  UvdResultFile::write(fewerPath, fewer);
  EXPECT_THROW(UvdResultScoring::score(fewerPath, *recording), Error);
}
