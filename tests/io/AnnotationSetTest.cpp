// The annotation sidecar: round trips, strict reading, saves that survive being interrupted, exports.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/io/AnnotationSet.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/io/UvdResultFile.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <fstream>

using namespace hv;

namespace {

AnnotationSet sampleSet(int corrected) {
  AnnotationSet set;
  set.recording = "synth:5:40";
  set.frameCount = 40;
  set.jointLayout = "handview21";
  set.tagList.push_back("glove");
  for (int i = 0; i < corrected; ++i) {
    FrameAnnotation a;
    a.tags = {"occlusion", i % 2 ? "glove" : "wrong crop"};
    a.note = "frame " + std::to_string(i) + ": \"quoted\", ünïcode\nsecond line";
    a.flagged = i % 3 == 0;
    a.jointsXyzMm = Eigen::MatrixX3d::Random(21, 3) * 80 + Eigen::RowVector3d(0, 0, 500).replicate(21, 1);
    a.visible.assign(21, true);
    a.visible[4] = false;
    a.jointsFrom = "fused";
    set.setFrame(i % 40, a);
  }
  FrameAnnotation noteOnly;
  noteOnly.note = "only a note";
  set.setFrame(39, noteOnly);
  return set;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs `save` in a child process whose files may not grow past `limitBytes`: the kernel stops it in the
// middle of writing (SIGXFSZ kills it, or, with the signal ignored, the write fails).
int saveInLimitedChild(const std::function<void()>& save, rlim_t limitBytes, bool ignoreSignal) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (ignoreSignal) std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{limitBytes, limitBytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      save();
    } catch (const Error& e) {
      _exit(std::string(e.what()).find("writing failed") != std::string::npos ? 3 : 4);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST(AnnotationSet, RoundTripKeepsEverything) {
  const test::TempDir dir("hv_annotations");
  const AnnotationSet set = sampleSet(3);
  const std::string path = FileSystem::join(dir.path(), "a.annotations.json");
  set.write(path);
  const AnnotationSet back = AnnotationSet::read(path);
  EXPECT_EQ(back.toJson(), set.toJson());
  ASSERT_EQ(back.frames().size(), 4u);
  for (const auto& [index, a] : set.frames()) EXPECT_TRUE(back.frame(index) == a) << index;  // doubles exactly
  EXPECT_EQ(back.tagList, set.tagList);
  EXPECT_EQ(back.correctedFrames(), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(back.frame(17).empty());
  EXPECT_FALSE(FileSystem::exists(path + ".part"));

  AnnotationSet edited = back;
  edited.setFrame(39, FrameAnnotation());  // emptied: gone
  EXPECT_EQ(edited.frames().size(), 3u);
  EXPECT_EQ(AnnotationSet::sidecarPath("data/rec/"), "data/rec.annotations.json");
  EXPECT_EQ(AnnotationSet::sidecarPath("synth:5:40"), "synth-5-40.annotations.json");
  const std::string before = AnnotationSet::fingerprint(path);
  EXPECT_FALSE(before.empty());
  edited.write(path);
  EXPECT_NE(AnnotationSet::fingerprint(path), before);
  EXPECT_EQ(AnnotationSet::fingerprint(path + ".missing"), "");
}

TEST(AnnotationSet, ReadingIsStrict) {
  const test::TempDir dir("hv_annotations_bad");
  const std::string good = sampleSet(1).toJson();
  auto expectError = [&](std::string text, const std::string& expected) {
    const std::string path = FileSystem::join(dir.path(), "bad.json");
    std::ofstream(path) << text;
    try {
      AnnotationSet::read(path);
      ADD_FAILURE() << "no error for " << expected;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  expectError(replaced("\"flagged\"", "\"colour\": 1, \"flagged\""), "unknown field 'colour'");
  expectError(replaced("\"frame\": 0", "\"frame\": 40"), "outside the recording");
  expectError(replaced("\"joint_layout\": \"handview21\"", "\"joint_layout\": \"nyu14\""), "layout has 14");
  expectError(replaced("\"flagged\": true", "\"flagged\": \"yes\""), "flagged");
  expectError(good.substr(0, good.size() / 2), "bad.json");
  expectError(replaced("handview-annotations", "handview-recording"), "not a HandView annotation file");
  // Out of range: taken as an int, frame 2^32 + 1 would become frame 1 and frame_count 2^32 + 40 be 40.
  expectError(replaced("\"frame\": 0", "\"frame\": 4294967297"), "frame 4294967297 is outside the recording");
  expectError(replaced("\"frame\": 0", "\"frame\": -1"), "frame -1 is outside the recording");
  expectError(replaced("\"frame_count\": 40", "\"frame_count\": 4294967336"), "frame_count 4294967336 is out of range");
  // Not finite (JSON has no NaN; a number beyond a double is refused naming the file), a joint with two
  // values, a visibility list one too long, a coordinate of the wrong type.
  auto firstJoint = [&](const std::string& insert) {
    std::string s = good;
    const size_t at = s.find('[', s.find("\"joints_xyz_mm\": [") + 18);
    return s.insert(at + 1, insert);
  };
  expectError(firstJoint("1e999, "), "bad.json");
  std::string two = good;
  const size_t joint = two.find('[', two.find("\"joints_xyz_mm\": [") + 18);
  two.erase(joint + 1, two.find(',', joint) - joint);  // drops x
  expectError(two, "joint 0 needs x, y, z");
  expectError(replaced("\"visible\": [", "\"visible\": [true, "), "one entry per joint");
  expectError(firstJoint("\"1\", "), "bad.json");
}

TEST(AnnotationSet, InterruptedSaveLeavesThePreviousFileWhole) {
  const test::TempDir dir("hv_annotations_crash");
  const std::string path = FileSystem::join(dir.path(), "rec.annotations.json");
  const AnnotationSet old = sampleSet(2);
  old.write(path);
  const std::string oldText = readAll(path);
  const AnnotationSet bigger = sampleSet(40);  // several times the old file
  const std::string newText = bigger.toJson();
  ASSERT_GT(newText.size(), 2 * oldText.size());
  const rlim_t half = newText.size() / 2;

  // Killed by the kernel half-way through writing the new file.
  const int killed = saveInLimitedChild([&] { bigger.write(path); }, half, false);
  ASSERT_TRUE(WIFSIGNALED(killed)) << "status " << killed;
  EXPECT_EQ(WTERMSIG(killed), SIGXFSZ);
  EXPECT_EQ(readAll(path), oldText);
  EXPECT_EQ(AnnotationSet::read(path).toJson(), old.toJson());
  EXPECT_LE(FileSystem::fileSize(path + ".part"), half);  // the half-written temporary, never renamed

  // A device that refuses more data: the save reports it, the old file stays, the temporary is gone.
  const int failed = saveInLimitedChild([&] { bigger.write(path); }, half, true);
  ASSERT_TRUE(WIFEXITED(failed));
  EXPECT_EQ(WEXITSTATUS(failed), 3);
  EXPECT_EQ(readAll(path), oldText);
  EXPECT_FALSE(FileSystem::exists(path + ".part"));

  // Unhindered, the next save replaces it.
  bigger.write(path);
  EXPECT_EQ(AnnotationSet::read(path).toJson(), newText);
}

TEST(AnnotationSet, CorrectionsExportAsGroundTruth) {
  const test::TempDir dir("hv_annotations_export");
  const auto source = openRecording("synth:5:6");
  AnnotationSet set;
  set.recording = "synth:5:6";
  set.frameCount = 6;
  set.jointLayout = source->jointLayout();
  for (int i : {1, 4}) {
    FrameAnnotation a;
    a.jointsXyzMm = *source->frame(i).groundTruthXyzMm + Eigen::MatrixX3d::Constant(21, 3, 2.5 * i);
    a.visible.assign(21, true);
    a.jointsFrom = "truth";
    set.setFrame(i, a);
  }
  const std::string recordingDir = FileSystem::join(dir.path(), "corrected");
  set.writeRecording(recordingDir, *source);
  const HandViewRecording corrected(recordingDir);
  ASSERT_EQ(corrected.frameCount(), 2);
  EXPECT_EQ(corrected.jointLayout(), "handview21");
  EXPECT_LT((*corrected.frame(1).groundTruthXyzMm - *set.frame(4).jointsXyzMm).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(corrected.frame(0).depthMm, source->frame(1).depthMm);
  // Exporting into the recording the frames come from would overwrite its frame 0 with frame 1, and so on.
  AnnotationSet again;
  again.recording = recordingDir;
  again.frameCount = 2;
  again.jointLayout = set.jointLayout;
  again.setFrame(1, set.frame(4));
  EXPECT_THROW(again.writeRecording(recordingDir, corrected), Error);
  EXPECT_EQ(HandViewRecording(recordingDir).frame(0).depthMm, source->frame(1).depthMm);

  const std::string uvdPath = FileSystem::join(dir.path(), "corrected.txt");
  set.writeUvd(uvdPath, source->intrinsics());
  const auto uvd = UvdResultFile::read(uvdPath);
  ASSERT_EQ(uvd.size(), 2u);
  const Eigen::Vector3d back = source->intrinsics().uvdToXyz(uvd[1].row(3).transpose());
  EXPECT_LT((back - set.frame(4).jointsXyzMm->row(3).transpose()).norm(), 0.01);

  EXPECT_THROW(AnnotationSet().writeUvd(uvdPath, source->intrinsics()), Error);
}

// What the studio's frame filter picks: each kind of annotation by its own filter, an empty one by none.
TEST(FrameAnnotation, MatchesTheTimelinesFilters) {
  FrameAnnotation none, tagged, flagged, corrected;
  tagged.tags = {"occlusion"};
  flagged.flagged = true;
  corrected.jointsXyzMm = Eigen::MatrixX3d::Zero(21, 3);
  for (const char* filter : {"all", "annotated", "flagged", "corrected", "tag:occlusion"}) {
    EXPECT_FALSE(none.matches(filter)) << filter;
  }
  for (const FrameAnnotation* a : {&tagged, &flagged, &corrected}) {
    EXPECT_TRUE(a->matches("annotated"));
    EXPECT_FALSE(a->matches("all"));
  }
  EXPECT_TRUE(tagged.matches("tag:occlusion"));
  EXPECT_FALSE(tagged.matches("tag:blur"));
  EXPECT_FALSE(tagged.matches("flagged"));
  EXPECT_TRUE(flagged.matches("flagged"));
  EXPECT_FALSE(flagged.matches("corrected"));
  EXPECT_TRUE(corrected.matches("corrected"));
  EXPECT_FALSE(corrected.matches("tag:"));
}
