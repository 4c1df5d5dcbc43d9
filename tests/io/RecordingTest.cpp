// Recordings: the HandView format round trip, PNG folders and images, and bad manifests named clearly.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"

#include <gtest/gtest.h>
#include <fstream>

using namespace hv;

namespace {

const CameraIntrinsics kNyu = CameraIntrinsics::preset(Dataset::Nyu);

std::vector<DepthFrame> threeFrames() {
  std::vector<DepthFrame> frames;
  for (int i = 0; i < 3; ++i) {
    test::BlobScene scene;
    scene.centreMm = {-40.0 + 40 * i, 10, 450.0 + 30 * i};
    DepthFrame f = test::renderBlobScene(scene, kNyu);
    Eigen::MatrixX3d joints(21, 3);
    for (int j = 0; j < 21; ++j) joints.row(j) = scene.centreMm.transpose() + Eigen::RowVector3d(j, -j, 0.5 * j);
    f.groundTruthXyzMm = joints;
    f.layoutName = "handview21";
    frames.push_back(f);
  }
  return frames;
}

void expectError(const std::function<void()>& f, const std::string& words) {
  try {
    f();
    FAIL() << "expected an error with: " << words;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(HandViewRecording, RoundTrip) {
  const test::TempDir dir("hv_recording");
  const auto frames = threeFrames();
  HandViewRecording::write(dir.file("rec"), "three blobs", frames);
  const auto recording = openRecording(dir.file("rec"));
  ASSERT_EQ(recording->frameCount(), 3);
  EXPECT_EQ(recording->name(), "three blobs");
  EXPECT_EQ(recording->jointLayout(), "handview21");
  EXPECT_DOUBLE_EQ(recording->intrinsics().fx, kNyu.fx);
  for (int i : {2, 0, 1, 2}) {  // out of order and again: read lazily, cached
    const DepthFrame f = recording->frame(i);
    EXPECT_EQ(f.depthMm, frames[i].depthMm);
    ASSERT_TRUE(f.groundTruthXyzMm.has_value());
    EXPECT_LT((*f.groundTruthXyzMm - *frames[i].groundTruthXyzMm).cwiseAbs().maxCoeff(), 1e-9);
  }
  expectError([&] { recording->frame(3); }, "no frame 3");
}

// A recording already in the folder is never written over frame by frame, unless asked to be replaced.
TEST(HandViewRecording, WritingOverARecordingIsRefused) {
  const test::TempDir dir("hv_recording_refused");
  const auto frames = threeFrames();
  HandViewRecording::write(dir.file("rec"), "first", frames);
  const std::string before = test::readText(dir.file("rec/recording.json"));
  const std::vector<DepthFrame> other = {frames[2]};
  expectError([&] { HandViewRecording::write(dir.file("rec"), "second", other); },
              dir.file("rec") + ": already holds a recording");
  EXPECT_EQ(test::readText(dir.file("rec/recording.json")), before);
  const HandViewRecording kept(dir.file("rec"));
  ASSERT_EQ(kept.frameCount(), 3);
  EXPECT_EQ(kept.frame(0).depthMm, frames[0].depthMm);

  HandViewRecording::write(
      dir.file("rec"), "second", 1, [&](int) { return frames[2]; }, true);
  const HandViewRecording replaced(dir.file("rec"));
  EXPECT_EQ(replaced.name(), "second");
  ASSERT_EQ(replaced.frameCount(), 1);
  EXPECT_EQ(replaced.frame(0).depthMm, frames[2].depthMm);
}

TEST(HandViewRecording, BadManifestsNameTheProblem) {
  const test::TempDir dir("hv_recording_bad");
  HandViewRecording::write(dir.file("rec"), "r", threeFrames());
  const std::string manifest = dir.file("rec/recording.json");
  const std::string good = test::readText(manifest);
  auto rewrite = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(manifest) << text;
  };
  rewrite("\"version\"", "\"colour\": 3, \"version\"");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "unknown field 'colour'");
  rewrite("\"handview21\"", "21");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "joint_layout: type must be string");
  rewrite("\"handview21\"", "\"nyu14\"");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "21 joints, nyu14 has 14");
  rewrite("depth/000001.png", "depth/000099.png");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "000099.png is missing");
  rewrite("\"frames\"", "\"frames\": [], \"x\"");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "recording.json");
  std::ofstream(manifest) << "{ not json";
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "recording.json");
  expectError([&] { openRecording(dir.file("nothing")); }, "no such file or folder");
}

TEST(PngSequenceRecording, FoldersAndImages) {
  const test::TempDir dir("hv_pngs");
  const auto frames = threeFrames();
  FileSystem::makeDirectories(dir.file("seq"));
  DepthImageFile::write(dir.file("seq/b.png"), frames[1]);
  DepthImageFile::write(dir.file("seq/a.png"), frames[0]);
  std::ofstream(dir.file("seq/notes.txt")) << "ignored";
  const auto sequence = openRecording(dir.file("seq"));
  ASSERT_EQ(sequence->frameCount(), 2);
  EXPECT_EQ(sequence->frame(0).depthMm, frames[0].depthMm);  // name order
  EXPECT_EQ(sequence->frame(1).depthMm, frames[1].depthMm);
  EXPECT_EQ(sequence->frame(0).intrinsics.width, 640);
  const auto single = openRecording(dir.file("seq/b.png"));
  EXPECT_EQ(single->frameCount(), 1);
  FileSystem::makeDirectories(dir.file("empty"));
  expectError([&] { openRecording(dir.file("empty")); }, "neither a HandView recording");
  CameraIntrinsics icvl = CameraIntrinsics::preset(Dataset::Icvl);
  expectError([&] { openRecording(dir.file("seq"), icvl)->frame(0); }, "320x240");
}

// Each class of damage to recording.json is refused at open naming it (and the frame); a damaged depth PNG
// is refused when its frame is first read, naming the PNG.
TEST(HandViewRecording, DamageIsBlamedOnTheFileThatHasIt) {
  const test::TempDir dir("hv_recording_damaged");
  HandViewRecording::write(dir.file("rec"), "r", threeFrames());
  const std::string manifest = dir.file("rec/recording.json");
  const std::string good = test::readText(manifest);
  auto rewrite = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(manifest) << text;
  };
  // The first joint of frame 1 is (0, 10, 480): its depth moved behind the camera, or far out of range.
  rewrite("480.0", "-480.0");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "recording.json: frame 1: joint 0 has depth -480");
  rewrite("480.0", "4.8e9");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "recording.json: frame 1: joint 0 lies");
  rewrite("480.0", "\"480\"");  // wrong type
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "recording.json");
  rewrite("480.0", "1e999");  // not finite: JSON has no NaN, and a number beyond a double is refused
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "recording.json");
  rewrite("\"width\": 640", "\"width\": 2147483648");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "camera: width 2147483648 lies outside 1..16384");
  rewrite("\"height\": 480", "\"height\": 0");
  expectError([&] { HandViewRecording r(dir.file("rec")); }, "camera: height 0 lies outside");
  std::ofstream(manifest) << good.substr(0, good.size() / 2);  // truncated
  expectError([&] { HandViewRecording r(dir.file("rec")); }, manifest + ":");

  std::ofstream(manifest) << good;
  const std::string png = dir.file("rec/depth/000001.png");
  test::writeTruncatedCopy(png, png + ".cut", FileSystem::fileSize(png) / 2);
  FileSystem::rename(png + ".cut", png);
  const HandViewRecording recording(dir.file("rec"));
  EXPECT_NO_THROW(recording.frame(0));
  expectError([&] { recording.frame(1); }, png + ":");
  std::ofstream(png, std::ios::binary | std::ios::trunc) << "\x89PNG\r\n\x1a\n";
  expectError([&] { recording.frame(1); }, png + ": truncated");
}

TEST(PngSequenceRecording, AFrameUnlikeTheFirstIsNamedWhenRead) {
  const test::TempDir dir("hv_pngs_damaged");
  const auto frames = threeFrames();
  FileSystem::makeDirectories(dir.file("seq"));
  DepthImageFile::write(dir.file("seq/a.png"), frames[0]);
  DepthFrame small;
  small.intrinsics = CameraIntrinsics::preset(Dataset::Icvl);
  small.depthMm.assign(320 * 240, 400.0f);
  DepthImageFile::write(dir.file("seq/b.png"), small);
  std::ofstream(dir.file("seq/c.png")) << "not a png";
  const auto sequence = openRecording(dir.file("seq"));
  ASSERT_EQ(sequence->frameCount(), 3);
  EXPECT_NO_THROW(sequence->frame(0));
  expectError([&] { sequence->frame(1); }, dir.file("seq/b.png") + ": is 320x240, the camera expects 640x480");
  expectError([&] { sequence->frame(2); }, dir.file("seq/c.png") + ": not a PNG image");
  // The first image sets the camera: when it is damaged, opening names it.
  FileSystem::rename(dir.file("seq/c.png"), dir.file("seq/0.png"));
  expectError([&] { openRecording(dir.file("seq")); }, dir.file("seq/0.png") + ": not a PNG image");
}
