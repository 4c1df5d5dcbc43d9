// RecordingAnalyzer reads the next batch's frames while it estimates the current one: whatever batches
// are asked for, in whatever order, each frame must get the result that analyze() gives it alone.
#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>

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
  ModelBundleInfo info;
  info.backbone = "resnet18-tiny";
  info.jointLayout = JointLayout::handView21().name;
  const auto bundle = ModelBundle::createRandom(info, 3);
  const Pipeline pipeline(bundle);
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
