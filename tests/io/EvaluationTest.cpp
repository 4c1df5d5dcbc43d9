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
#include <string>
#include <vector>

using namespace hv;

namespace {

struct Reference {
  std::string method;
  std::string file;   // in tests/data/eval
  double mean;        // mm
  double success[4];  // % of frames whose worst joint is within 10, 20, 30, 40 mm
};

// The reference values for the toolkit's prediction files under its protocol and intrinsics, computed
// independently of this code; tests/data/README.md says which files are kept and why.
const std::vector<Reference> kNyuReference = {
    {"V2V-PoseNet", "CVPR18_NYU_V2V_PoseNet.txt", 8.419, {30.53, 71.24, 83.12, 88.09}},
};
const std::vector<Reference> kIcvlReference = {
    {"V2V-PoseNet", "CVPR18_ICVL_V2V_PoseNet.txt", 6.284, {45.30, 84.65, 93.92, 97.18}},
    {"Point-to-Point", "ECCV18_ICVL_Point-to-Point.txt", 6.328, {48.31, 84.52, 93.05, 97.49}},
};

void checkDataset(const std::vector<Reference>& table, Dataset id, const std::string& gtFile, int joints, int frames) {
  const CameraIntrinsics K = Evaluation::toolkitIntrinsics(id);
  const auto gt = Evaluation::toXyz(UvdResultFile::read(test::dataPath("eval/" + gtFile)), K);
  ASSERT_EQ(static_cast<int>(gt.size()), frames);
  ASSERT_EQ(gt[0].rows(), joints);
  for (const Reference& published : table) {
    const auto pred = Evaluation::toXyz(UvdResultFile::read(test::dataPath("eval/" + published.file), joints), K);
    const MethodEvaluation e = Evaluation::evaluate(published.method, gt, pred);
    std::cout << published.method << ": mean " << e.meanErrorMm << " mm (reference " << published.mean
              << "), S@10/20/30/40 " << 100 * e.successRate(10) << " " << 100 * e.successRate(20) << " "
              << 100 * e.successRate(30) << " " << 100 * e.successRate(40) << " %\n";
    EXPECT_NEAR(e.meanErrorMm, published.mean, 0.001) << published.method;
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(100 * e.successRate(10 * (k + 1)), published.success[k], 0.1) << published.method;
    EXPECT_EQ(e.successCurve.size(), 85u);
    EXPECT_DOUBLE_EQ(e.successCurve[20], e.successRate(20));
  }
}

}  // namespace

TEST(Evaluation, ReproducesThePublishedNyuNumbers) {
  checkDataset(kNyuReference, Dataset::Nyu, "nyu_test_groundtruth_label.txt", 14, 8252);
}

TEST(Evaluation, ReproducesThePublishedIcvlNumbers) {
  checkDataset(kIcvlReference, Dataset::Icvl, "icvl_test_groundtruth_label.txt", 16, 1596);
  // ICVL's native label files (image name + 48 numbers) hold the same ground truth; tests/data keeps the
  // first lines of each sequence (test_seq_1 is frames 0..701 of the label file, test_seq_2 from 702 on).
  const auto seq1 = UvdResultFile::read(test::dataPath("eval/test_seq_1.txt"), 16, true);
  const auto seq2 = UvdResultFile::read(test::dataPath("eval/test_seq_2.txt"), 16, true);
  const auto all = UvdResultFile::read(test::dataPath("eval/icvl_test_groundtruth_label.txt"));
  ASSERT_EQ(seq1.size(), 40u);
  ASSERT_EQ(seq2.size(), 40u);
  for (size_t i = 0; i < seq1.size(); ++i) {
    EXPECT_LT((seq1[i] - all[i]).cwiseAbs().maxCoeff(), 1e-9) << i;
    EXPECT_LT((seq2[i] - all[702 + i]).cwiseAbs().maxCoeff(), 1e-9) << 702 + i;
  }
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
