// RecordingAnalyzer reads the next batch's frames while it estimates the current one: whatever batches
// are asked for, in whatever order, each frame must get the result that analyze() gives it alone. Its
// full results, written as JSON and read again, still select as the analysis did, uniform subsets too.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/io/AnalysedFrame.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>
#include <fstream>
#include <sstream>

using namespace hv;

namespace {

// The procedural hand, with one frame that cannot be read (as a corrupt file would be).
class RecordingWithABadFrame : public RecordingSource {
 public:
  RecordingWithABadFrame(int frames, int bad)
      : synthetic_(openRecording("synth:1000003:" + std::to_string(frames))), bad_(bad) {}
  std::string name() const override { return synthetic_->name(); }
  int frameCount() const override { return synthetic_->frameCount(); }
  DepthFrame frame(int index) const override {
    if (index == bad_) throw Error("frame " + std::to_string(index) + ": unreadable");
    return synthetic_->frame(index);
  }
  CameraIntrinsics intrinsics() const override { return synthetic_->intrinsics(); }
  std::string jointLayout() const override { return synthetic_->jointLayout(); }

 private:
  std::unique_ptr<RecordingSource> synthetic_;
  int bad_;
};

// A small model of random weights: what is compared is the analyzer against itself.
std::shared_ptr<ModelBundle> tinyModel(std::uint64_t seed) {
  ModelBundleInfo info;
  info.backbone = "resnet18-tiny";
  info.jointLayout = JointLayout::handView21().name;
  return ModelBundle::createRandom(info, seed);
}

void expectSame(const std::vector<FrameResult>& got, const std::vector<FrameResult>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (size_t k = 0; k < got.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(expected[k].frame));
    EXPECT_EQ(got[k].frame, expected[k].frame);
    EXPECT_EQ(got[k].name, expected[k].name);
    EXPECT_EQ(got[k].error, expected[k].error);
    EXPECT_EQ(got[k].views, expected[k].views);
    ASSERT_EQ(got[k].xyzMm.rows(), expected[k].xyzMm.rows());
    if (got[k].ok()) {
      EXPECT_LT((got[k].xyzMm - expected[k].xyzMm).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

}  // namespace

TEST(RecordingAnalyzer, BatchesReadAheadGiveTheFrameByFrameResults) {
  const Pipeline pipeline(tinyModel(3));
  const RecordingWithABadFrame recording(7, 4);
  RecordingAnalyzerOptions options;
  options.selection.selector = Selector::Student;
  options.selection.views = 3;
  options.locator = LocatorMode::Automatic;  // follows the hand from frame to frame: order matters

  const auto oneByOne = [&](const std::vector<int>& indices) {
    RecordingAnalyzer analyzer(pipeline, recording, options);
    std::vector<FrameResult> out;
    for (int i : indices) out.push_back(analyzer.analyze(i));
    return out;
  };
  const std::vector<FrameResult> expected = oneByOne({0, 1, 2, 3, 4, 5, 6});
  ASSERT_TRUE(expected[0].ok()) << expected[0].error;
  EXPECT_NE(expected[4].error.find("unreadable"), std::string::npos) << expected[4].error;

  {  // each call names the batch after it, as `handview analyze` does
    RecordingAnalyzer ahead(pipeline, recording, options);
    std::vector<FrameResult> got = ahead.analyzeBatch({0, 1, 2}, {3, 4, 5});
    for (FrameResult& r : ahead.analyzeBatch({3, 4, 5}, {6})) got.push_back(std::move(r));
    for (FrameResult& r : ahead.analyzeBatch({6})) got.push_back(std::move(r));
    expectSame(got, expected);
  }
  {  // a call for other frames than were read ahead reads its own; one left unused is dropped
    RecordingAnalyzer other(pipeline, recording, options);
    std::vector<FrameResult> got = other.analyzeBatch({0, 1, 2}, {3, 4, 5});
    for (FrameResult& r : other.analyzeBatch({5, 6}, {0})) got.push_back(std::move(r));
    expectSame(got, oneByOne({0, 1, 2, 5, 6}));
  }
}

// `analyze --full` JSON keeps the teacher over each uniform subset, so that the studio opening it offers
// UNIFORM-N for every N (before, only N = 25); a subset that is not one, or logits of the wrong count,
// are refused naming the file and the frame.
TEST(RecordingAnalyzer, FullJsonResultsSelectEveryUniformSubsetAsTheAnalysisDid) {
  const auto bundle = tinyModel(5);
  const Pipeline pipeline(bundle);
  const auto recording = openRecording("synth:1000003:2");
  RecordingAnalyzerOptions options;
  options.fullAnalysis = true;
  RecordingAnalyzer analyzer(pipeline, *recording, options);
  FrameResults results = analyzer.header();
  FrameAnalysis analysis;
  results.frames.push_back(analyzer.analyze(0, &analysis));
  ASSERT_TRUE(results.frames[0].ok()) << results.frames[0].error;
  const test::TempDir dir("hv_full_results");
  const std::string path = dir.file("full.json");
  FrameResults::writeJson(path, results);
  const FrameResults read = FrameResults::readJson(path);
  const AnalysedFrame opened =
      AnalysedFrame::fromResult(read.frames.at(0), recording->intrinsics(), bundle->info().cubeMm, std::nullopt);
  for (int n : {1, 3, 9, 15, 25}) {
    SCOPED_TRACE("UNIFORM-" + std::to_string(n));
    SelectionOptions uniform;
    uniform.selector = Selector::Uniform;
    uniform.views = n;
    const Estimate fresh = select(analysis, uniform), again = select(opened.analysis, uniform);
    EXPECT_EQ(again.views, fresh.views);
    ASSERT_EQ(again.weights.size(), fresh.weights.size());
    for (size_t k = 0; k < fresh.weights.size(); ++k) EXPECT_NEAR(again.weights[k], fresh.weights[k], 1e-12);
    EXPECT_LT((again.xyzMm - fresh.xyzMm).cwiseAbs().maxCoeff(), 1e-9);
  }

  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string good = text.str();
  const auto refused = [&](const std::string& from, const std::string& to, const std::string& reason) {
    std::string bad = good;
    const size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    const std::string badPath = dir.file("bad.json");
    std::ofstream(badPath) << bad;
    try {
      FrameResults::readJson(badPath);
      ADD_FAILURE() << "accepted: " << to;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(badPath + ": frame 0: uniform_teacher_logits"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  refused("\"9\":", "\"8\":", "'8' is not a uniform subset");
  refused("\"1\": [", "\"1\": [0.5, ", "one logit per view of the subset (1), not 2");
}
