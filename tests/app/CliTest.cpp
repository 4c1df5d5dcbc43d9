// The handview command line's contract: --version, --help, and exit code 2 for usage errors.
#include "../core/TestData.h"
#include "CliRun.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "hv/io/AnnotationSet.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/HandViewRecording.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {
using Result = hv::test::CliResult;
Result run(const std::string& args) { return hv::test::runCli(args); }
}  // namespace

TEST(Cli, VersionNamesTheLibraries) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("handview 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("LibTorch"), std::string::npos) << r.output;
}

TEST(Cli, HelpHasAnExample) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("Examples"), std::string::npos) << r.output;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("--no-such-flag").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
}

TEST(Cli, InfoDescribesABundleAndFailsClearly) {
  const hv::test::TempDir tmp("hv_cli_bundle");
  const std::string dir = tmp.file("bundle");
  hv::ModelBundleInfo info;
  info.name = "cli-test";
  info.backbone = "resnet18";
  hv::ModelBundle::createRandom(info, 3)->save(dir);
  const Result text = run("info " + dir);
  EXPECT_EQ(text.code, 0) << text.output;
  EXPECT_NE(text.output.find("RANDOM, UNTRAINED"), std::string::npos) << text.output;
  const Result json = run("info " + dir + " --json");
  EXPECT_EQ(json.code, 0) << json.output;
  const hv::Json parsed = hv::Json::parse(json.output);
  EXPECT_EQ(parsed.at("joints").get<std::int64_t>(), 14);
  EXPECT_EQ(parsed.at("backbone").get<std::string>(), "resnet18");
  const Result missing = run("info /nonexistent/bundle");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/bundle"), std::string::npos);
  EXPECT_EQ(run("info").code, 2);
}

TEST(Cli, EvalPrintsTheTableAndJson) {
  const std::string eval = hv::test::dataPath("eval/");
  const hv::test::TempDir tmp("hv_cli_eval");
  const std::string plot = tmp.file("curves.png");
  const Result r = run("eval --dataset icvl --gt " + eval + "icvl_test_groundtruth_label.txt --pred " + eval +
                       "CVPR18_ICVL_V2V_PoseNet.txt --json --plot " + plot);
  ASSERT_EQ(r.code, 0) << r.output;
  const hv::Json parsed = hv::Json::parse(r.output);
  const auto& method = parsed.at("methods").at(0);
  EXPECT_EQ(method.at("frames").get<std::int64_t>(), 1596);
  EXPECT_EQ(method.at("per_joint_error_mm").size(), 16u);
  EXPECT_GT(method.at("success_rate").at("20").get<double>(), 0.5);
  EXPECT_TRUE(std::ifstream(plot).good());
  // Predictions with another joint count: exit 1 naming the file and line; a bad dataset: usage, exit 2.
  const Result mismatch = run("eval --dataset icvl --gt " + eval + "icvl_test_groundtruth_label.txt --pred " + eval +
                              "CVPR18_NYU_V2V_PoseNet.txt");
  EXPECT_EQ(mismatch.code, 1);
  EXPECT_NE(mismatch.output.find("CVPR18_NYU_V2V_PoseNet.txt:1"), std::string::npos) << mismatch.output;
  EXPECT_EQ(run("eval --dataset kinect --gt a --pred b").code, 2);
}

TEST(Cli, RenderWritesTheTwentyFiveViews) {
  const hv::test::TempDir tmp("hv_cli_render");
  const std::string dir = tmp.file("views");
  const std::string image = tmp.file("scene.png");
  hv::test::BlobScene scene;
  scene.table = true;
  scene.tableNearMm = 460;
  const hv::CameraIntrinsics K = hv::CameraIntrinsics::preset(hv::Dataset::Nyu);
  hv::DepthImageFile::write(image, hv::test::renderBlobScene(scene, K));
  const Result r = run("render " + image + " --out " + dir + " --cube 280 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(hv::Json::parse(r.output).at("views").get<std::int64_t>(), 25);
  for (int n = 0; n < 25; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "/view%02d_", n);
    EXPECT_TRUE(hv::FileSystem::isFile(dir + name + "depth.png")) << name;
    EXPECT_TRUE(hv::FileSystem::isFile(dir + name + "colour.png")) << name;
  }
  EXPECT_TRUE(hv::FileSystem::isFile(dir + "/views.png"));
  // View 12 is the original camera: the crop itself, in whole millimetres.
  hv::CameraIntrinsics crop{1, 1, 0, 0, 176, 176};
  const hv::DepthFrame original = hv::DepthImageFile::read(dir + "/view12_depth.png", crop);
  const hv::DepthFrame tilted = hv::DepthImageFile::read(dir + "/view02_depth.png", crop);
  const auto measured = [](const hv::DepthFrame& f) {
    return std::count_if(f.depthMm.begin(), f.depthMm.end(), [](float d) { return d > 0; });
  };
  EXPECT_GT(measured(original), 2000);
  EXPECT_GT(measured(tilted), 500);
  EXPECT_NE(original.depthMm, tilted.depthMm);
  // A recording folder works the same, by frame index; `info` reads it strictly.
  const std::string recording = tmp.file("recording");
  hv::HandViewRecording::write(recording, "cli",
                               {hv::test::renderBlobScene(scene, K), hv::test::renderBlobScene(scene, K)});
  EXPECT_EQ(run("render " + recording + " --frame 1 --out " + dir + "2").code, 0);
  EXPECT_EQ(run("render " + recording + " --frame 2 --out " + dir + "2").code, 1);
  const Result info = run("info " + recording + " --json");
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_EQ(hv::Json::parse(info.output).at("frames").get<std::int64_t>(), 2);
  EXPECT_EQ(run("render " + dir + "/missing.png --out " + dir).code, 1);
  EXPECT_EQ(run("render " + image).code, 2);  // --out is required
}

TEST(Cli, NewSubcommandsHaveExamplesAndRejectBadUsage) {
  for (const char* sub : {"analyze", "merge", "train", "bench"}) {
    const Result help = run(std::string(sub) + " --help");
    EXPECT_EQ(help.code, 0) << sub;
    EXPECT_NE(help.output.find("Example"), std::string::npos) << sub << ": " << help.output;
  }
  EXPECT_EQ(run("analyze").code, 2);                                         // RECORDING missing
  EXPECT_EQ(run("analyze synth:1:2 --views 40").code, 2);                    // out of range
  EXPECT_EQ(run("analyze synth:1:2 --selector uniform --views 4").code, 2);  // no uniform subset of 4
  EXPECT_EQ(run("analyze synth:1:2 --shard 3/2").code, 2);
  EXPECT_EQ(run("analyze synth:1:2 --frames 5:1").code, 2);
  EXPECT_EQ(run("analyze synth:1:2 --batch 0").code, 2);
  EXPECT_EQ(run("analyze synth:1:2 --precision fp64").code, 2);
  EXPECT_EQ(run("bench --graphs maybe").code, 2);
  EXPECT_EQ(run("analyze synth:1:2 --graphs always").code, 2);  // auto, on or off
  EXPECT_EQ(run("analyze synth:1:2 --channels-last auto").code, 2);
  EXPECT_EQ(run("analyze synth:1:2 --in-flight 9").code, 2);  // 1 to 8
  EXPECT_EQ(run("bench --in-flight 0").code, 2);
  const Result column = run("bench --columns UNIFORM-25,LIGHT-4");
  EXPECT_EQ(column.code, 2);
  EXPECT_NE(column.output.find("LIGHT-4"), std::string::npos) << column.output;
  EXPECT_EQ(run("train --stage student --out /tmp/x").code, 2);               // needs --model
  EXPECT_EQ(run("train --keep-best --data synth:1:2 --out /tmp/x").code, 2);  // nothing held out to judge by
  EXPECT_EQ(run("merge --out x.json").code, 2);
  const Result missing = run("analyze synth:1:2 --model /no/such/model");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("/no/such/model"), std::string::npos) << missing.output;
}

// --columns keeps only the asked columns of the official table, named in any case, with a hyphen for a space.
// The run's description is what ran: the CPU's fp32 and one batch, whatever the CUDA options ask.
TEST(Cli, BenchMeasuresOnlyTheAskedColumns) {
  const Result r =
      run("bench --device cpu --backbone resnet18 --batch 1 --frames 1 --seconds 0.001 "
          "--columns single-view,light-1 --precision bf16 --in-flight 3 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cpu, fp32, CUDA graphs off, channels-last off, fused convolutions off, 1 batch in flight"),
            std::string::npos)
      << r.output;
  const hv::Json out = hv::Json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(out.at("precision").get<std::string>(), "fp32");
  EXPECT_EQ(out.at("batches_in_flight").get<double>(), 1.0);
  const hv::Json& rows = out.at("rows");
  ASSERT_EQ(rows.size(), 1u);
  std::vector<std::string> names;
  for (const auto& [name, value] : rows[0].items()) {
    if (name != "batch") {
      names.push_back(name);
      EXPECT_GT(value.get<double>(), 0.0) << name;
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"LIGHT-1", "single view"}));
}

// The whole loop at toy scale: train a tiny teacher, distill its student, analyze sharded and merged,
// the table, and a resumed run that refuses to overwrite silently.
TEST(Cli, TrainThenAnalyzeShardedAndMerged) {
  hv::test::TempDir dir("hv_cli_train");
  const std::string teacher = dir.file("teacher"), bundle = dir.file("bundle");
  const std::string common = " --backbone resnet18-tiny --frames 6 --batch 2 --eval-frames 2 --device cpu --quiet";
  ASSERT_EQ(run("train --stage teacher --steps 2 --out " + teacher + common).code, 0);
  const Result again = run("train --stage teacher --steps 2 --out " + teacher + common);
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  const Result resumed = run("train --stage teacher --steps 3 --resume --json --out " + teacher + common);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(hv::Json::parse(resumed.output.substr(resumed.output.find('{'))).at("steps").get<std::int64_t>(), 3);
  ASSERT_EQ(run("train --stage student --steps 2 --model " + teacher + " --out " + bundle + common).code, 0);

  const std::string recording = "synth:1000003:4";
  const std::string opts = " --model " + bundle + " --device cpu --selector student --views 3 --quiet";
  ASSERT_EQ(run("analyze " + recording + opts + " --shard 0/2 --out " + dir.file("p0.json")).code, 0);
  ASSERT_EQ(run("analyze " + recording + opts + " --shard 1/2 --out " + dir.file("p1.json")).code, 0);
  ASSERT_EQ(run("merge " + dir.file("p0.json") + " " + dir.file("p1.json") + " --out " + dir.file("m.json")).code, 0);
  const Result whole = run("analyze " + recording + opts + " --json --out " + dir.file("all.json"));
  ASSERT_EQ(whole.code, 0) << whole.output;
  auto framesOf = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return hv::Json::parse(s.str()).at("frames").dump();
  };
  EXPECT_EQ(framesOf(dir.file("m.json")), framesOf(dir.file("all.json")));
  // A lost part, a part twice or an unsharded file is an error, not a quietly shorter result.
  const Result lost = run("merge " + dir.file("p1.json") + " --out " + dir.file("lost.json"));
  EXPECT_EQ(lost.code, 1);
  EXPECT_NE(lost.output.find("shard 0/2 is missing"), std::string::npos) << lost.output;
  EXPECT_FALSE(hv::FileSystem::exists(dir.file("lost.json")));
  EXPECT_EQ(run("merge " + dir.file("p0.json") + " " + dir.file("p0.json") + " --out " + dir.file("lost.json")).code,
            1);
  // Batches of 3 (3 + 1 frames: the last one short) give the same frames in the same order, and so do
  // batches of 1 with 3 in flight (chunks of 3 frames).
  ASSERT_EQ(run("analyze " + recording + opts + " --batch 3 --out " + dir.file("b.json")).code, 0);
  EXPECT_EQ(framesOf(dir.file("b.json")), framesOf(dir.file("all.json")));
  ASSERT_EQ(run("analyze " + recording + opts + " --batch 1 --in-flight 3 --out " + dir.file("f.json")).code, 0);
  EXPECT_EQ(framesOf(dir.file("f.json")), framesOf(dir.file("all.json")));
  // Frames are read on every core, but the automatic locator must still follow the hand in frame order.
  const std::string tracked = "synth:5:5:sequence" + opts + " --locator auto";
  ASSERT_EQ(run("analyze " + tracked + " --batch 5 --out " + dir.file("t5.json")).code, 0);
  ASSERT_EQ(run("analyze " + tracked + " --batch 1 --out " + dir.file("t1.json")).code, 0);
  EXPECT_EQ(framesOf(dir.file("t5.json")), framesOf(dir.file("t1.json")));
  const Result unsharded =
      run("merge " + dir.file("p0.json") + " " + dir.file("all.json") + " --out " + dir.file("lost.json"));
  EXPECT_EQ(unsharded.code, 1);
  EXPECT_NE(unsharded.output.find("all.json: not the output of analyze --shard"), std::string::npos)
      << unsharded.output;
  const hv::Json summary = hv::Json::parse(whole.output.substr(whole.output.find('{')));
  EXPECT_EQ(summary.at("frames").get<std::int64_t>(), 4);
  EXPECT_GT(summary.at("mean_error_mm").get<double>(), 0);
  EXPECT_GT(summary.at("timings_ms").at("total").get<double>(), 0);

  const Result table = run("analyze " + recording + opts + " --table --json");
  ASSERT_EQ(table.code, 0) << table.output;
  const hv::Json t = hv::Json::parse(table.output.substr(table.output.find('{'))).at("table");
  for (const char* row : {"UNIFORM", "SELECT", "LIGHT"}) {
    for (const char* n : {"1", "3", "9", "15", "25"}) EXPECT_GT(t.at(row).at(n).get<double>(), 0) << row << n;
  }
  // UVD text and CSV of the same run.
  EXPECT_EQ(run("merge " + dir.file("p0.json") + " " + dir.file("p1.json") + " --out " + dir.file("m.txt")).code, 0);
  EXPECT_EQ(run("analyze " + recording + opts + " --out " + dir.file("all.csv")).code, 0);
}

TEST(Cli, CorrectedJointsExportedAsGroundTruthEvaluateToZero) {
  const hv::test::TempDir dir("hv_cli_annotations");
  const std::string recording = dir.file("rec");
  ASSERT_EQ(run("synth --out " + recording + " --frames 5 --seed 3 --quiet").code, 0);
  // A second synth into the folder is refused, unless --force.
  const Result again = run("synth --out " + recording + " --frames 2 --seed 4 --quiet");
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.output.find(recording + ": already holds a recording"), std::string::npos) << again.output;
  EXPECT_EQ(hv::HandViewRecording(recording).frameCount(), 5);
  EXPECT_EQ(run("synth --out " + recording + " --frames 5 --seed 3 --quiet --force").code, 0);
  const hv::HandViewRecording source(recording);
  hv::AnnotationSet set;
  set.recording = recording;
  set.frameCount = 5;
  set.jointLayout = source.jointLayout();
  for (int i : {1, 3}) {
    hv::FrameAnnotation a;
    a.tags = {"occlusion"};
    a.jointsXyzMm = *source.frame(i).groundTruthXyzMm;
    a.jointsXyzMm->row(8) += Eigen::RowVector3d(6, -4, 9);  // a corrected fingertip
    a.visible.assign(21, true);
    a.jointsFrom = "truth";
    set.setFrame(i, a);
  }
  hv::FrameAnnotation flag;
  flag.flagged = true;
  set.setFrame(4, flag);
  set.write(hv::AnnotationSet::sidecarPath(recording));

  const Result summary = run("annotations " + recording + " --tag occlusion --uvd " + dir.file("fixed.txt") +
                             " --recording-out " + dir.file("fixed") + " --json");
  ASSERT_EQ(summary.code, 0) << summary.output;
  const hv::Json json = hv::Json::parse(summary.output.substr(summary.output.find('{')));
  EXPECT_EQ(json.at("annotated_frames").get<std::int64_t>(), 3);
  EXPECT_EQ(json.at("flagged_frames").get<std::int64_t>(), 1);
  EXPECT_EQ(json.at("corrected_frames").size(), 2u);
  EXPECT_EQ(json.at("frames_with_tag")[1].get<std::int64_t>(), 3);

  // Re-imported as ground truth (the exported recording), the corrections are 0 mm from themselves...
  const Result self =
      run("eval --dataset generic --gt " + dir.file("fixed") + " --pred " + dir.file("fixed.txt") + " --json");
  ASSERT_EQ(self.code, 0) << self.output;
  const hv::Json m = hv::Json::parse(self.output).at("methods")[0];
  EXPECT_EQ(m.at("frames").get<std::int64_t>(), 2);
  EXPECT_LT(m.at("mean_error_mm").get<double>(), 0.002);  // UVD text keeps 3 decimals
  // ...and the original ground truth is off by the correction of one joint in 21.
  hv::AnnotationSet uncorrected = set;
  for (int i : {1, 3}) {
    hv::FrameAnnotation a = uncorrected.frame(i);
    a.jointsXyzMm = *source.frame(i).groundTruthXyzMm;
    uncorrected.setFrame(i, a);
  }
  uncorrected.writeUvd(dir.file("original.txt"), source.intrinsics());
  const Result against =
      run("eval --dataset generic --gt " + dir.file("fixed") + " --pred " + dir.file("original.txt") + " --json");
  ASSERT_EQ(against.code, 0) << against.output;
  const double expected = Eigen::Vector3d(6, -4, 9).norm() / 21;
  EXPECT_NEAR(hv::Json::parse(against.output).at("methods")[0].at("mean_error_mm").get<double>(), expected, 0.01);
  // A recording with other frames than the predictions is refused, naming the problem.
  const Result mismatch = run("eval --dataset generic --gt " + recording + " --pred " + dir.file("fixed.txt"));
  EXPECT_EQ(mismatch.code, 1) << mismatch.output;
  EXPECT_EQ(run("annotations " + dir.file("nowhere")).code, 1);
}

namespace {
// A random model with the tiny backbone (and a student): analyses take a fraction of a second.
std::string tinyModel(const hv::test::TempDir& dir) {
  const std::string path = dir.file("tiny");
  if (!hv::FileSystem::exists(path + "/model.json")) {
    hv::ModelBundleInfo info;
    info.name = "cli-test-tiny";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    hv::ModelBundle::createRandom(info, 5)->save(path);
  }
  return path;
}
std::string framesOf(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return hv::parseJson(s.str(), path).at("frames").dump();
}
}  // namespace

// The large-run format: analyze --out x.h5 holds what --full JSON holds (exactly: the JSON written from
// the .h5 equals analyze's own), shards merge into .h5 or JSON, and a damaged file is refused by name.
TEST(Cli, AnalyzeWritesAndMergesTheLargeRunFormat) {
  hv::test::TempDir dir("hv_cli_h5");
  const std::string recording = "synth:1000003:5";
  const std::string opts = " --model " + tinyModel(dir) + " --device cpu --selector student --views 3 --quiet";
  ASSERT_EQ(run("analyze " + recording + opts + " --full --out " + dir.file("all.json")).code, 0);
  const Result h5 = run("analyze " + recording + opts + " --out " + dir.file("all.h5"));
  ASSERT_EQ(h5.code, 0) << h5.output;
  ASSERT_EQ(run("analyze " + recording + opts + " --shard 0/2 --out " + dir.file("p0.h5")).code, 0);
  ASSERT_EQ(run("analyze " + recording + opts + " --shard 1/2 --out " + dir.file("p1.h5")).code, 0);
  const Result merged = run("merge " + dir.file("p1.h5") + " " + dir.file("p0.h5") + " --out " + dir.file("m.h5"));
  ASSERT_EQ(merged.code, 0) << merged.output;
  ASSERT_EQ(run("merge " + dir.file("m.h5") + " --out " + dir.file("whole.json")).code, 1);  // not a shard
  ASSERT_EQ(run("merge " + dir.file("p0.h5") + " " + dir.file("p1.h5") + " --out " + dir.file("m.json")).code, 0);
  EXPECT_EQ(framesOf(dir.file("m.json")), framesOf(dir.file("all.json")));
  // The merged .h5 is the whole run's, frame for frame: compare's mean difference is zero.
  const Result same = run("compare " + dir.file("all.h5") + " " + dir.file("m.h5") + " --json");
  ASSERT_EQ(same.code, 0) << same.output;
  const hv::Json summary = hv::parseJson(same.output.substr(same.output.find('{')), "compare --json");
  EXPECT_EQ(summary.at("frames").get<int>(), 5);
  EXPECT_EQ(summary.at("mean_difference_mm").get<double>(), 0.0);
  // A lost shard, a mix of formats, and a damaged file.
  const Result lost = run("merge " + dir.file("p1.h5") + " --out " + dir.file("lost.h5"));
  EXPECT_EQ(lost.code, 1);
  EXPECT_NE(lost.output.find("shard 0/2 is missing"), std::string::npos) << lost.output;
  EXPECT_FALSE(hv::FileSystem::exists(dir.file("lost.h5")));
  EXPECT_EQ(run("merge " + dir.file("p0.h5") + " " + dir.file("all.json") + " --out " + dir.file("lost.json")).code, 1);
  {
    std::ifstream in(dir.file("all.h5"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir.file("broken.h5"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const Result broken = run("compare " + dir.file("broken.h5") + " " + dir.file("all.h5"));
  EXPECT_EQ(broken.code, 1);
  EXPECT_NE(broken.output.find("broken.h5"), std::string::npos) << broken.output;
}

// Issue 29: finding the hand without labels, measured where a user sees it.
TEST(Cli, AnalyzeReportsTheCentreErrorAndTakesCentreFiles) {
  hv::test::TempDir dir("hv_cli_centre");
  hv::ModelBundleInfo info;
  info.backbone = "resnet18-tiny";
  info.jointLayout = "handview21";
  const std::string bundle = dir.file("bundle");
  hv::ModelBundle::createRandom(info, 4)->save(bundle);
  const std::string opts = " --model " + bundle + " --device cpu --selector uniform --views 1";

  const Result automatic = run("analyze synth:1000003:3 --locator auto --json" + opts);
  ASSERT_EQ(automatic.code, 0) << automatic.output;
  EXPECT_NE(automatic.output.find("has no learned centre refinement"), std::string::npos) << automatic.output;
  const hv::Json a = hv::parseJson(automatic.output.substr(automatic.output.find('{')), "analyze --json");
  EXPECT_EQ(a.at("centre_error").at("frames").get<int>(), 3);
  EXPECT_GT(a.at("centre_error").at("median_mm").get<double>(), 0);
  EXPECT_GT(a.at("centre_error").at("median_px").get<double>(), 0);
  EXPECT_GT(a.at("median_error_mm").get<double>(), 0);
  // With the ground truth's centre there is no centre error to report.
  const Result truth = run("analyze synth:1000003:3 --locator gt --json" + opts);
  ASSERT_EQ(truth.code, 0) << truth.output;
  EXPECT_FALSE(hv::parseJson(truth.output.substr(truth.output.find('{')), "analyze --json").contains("centre_error"));
  const Result text = run("analyze synth:1000003:3 --locator auto --quiet" + opts);
  EXPECT_NE(text.output.find("from the ground truth's"), std::string::npos) << text.output;

  // --table with either locator, and it says which one centred the crops.
  for (const char* locator : {"gt", "auto"}) {
    const Result table = run(std::string("analyze synth:1000003:2 --table --quiet --locator ") + locator + opts);
    ASSERT_EQ(table.code, 0) << table.output;
    EXPECT_NE(table.output.find(std::string("crops centred by ") + locator), std::string::npos) << table.output;
  }

  // A centre file: one line per frame; a bad line is refused naming the file and the line.
  {
    std::ofstream good(dir.file("centres.txt"));
    good << "10 -20 450\ninvalid\n-30 5 520\n";
    std::ofstream bad(dir.file("bad.txt"));
    bad << "10 -20 450\n10 -20\n-30 5 520\n";
  }
  const Result file = run("analyze synth:1000003:3 --json --locator file:" + dir.file("centres.txt") + opts);
  ASSERT_EQ(file.code, 0) << file.output;
  EXPECT_NE(file.output.find("centres.txt:2 says invalid"), std::string::npos) << file.output;
  EXPECT_EQ(hv::parseJson(file.output.substr(file.output.find('{')), "analyze --json").at("failed_frames").get<int>(),
            1);
  const Result refused = run("analyze synth:1000003:3 --locator file:" + dir.file("bad.txt") + opts);
  EXPECT_EQ(refused.code, 1);
  EXPECT_NE(refused.output.find("bad.txt:2:"), std::string::npos) << refused.output;
  EXPECT_EQ(run("analyze synth:1000003:3 --locator nearest" + opts).code, 2);

  // Synthetic clutter from the command line and in synth: URIs.
  EXPECT_EQ(run("synth --quiet --frames 2 --clutter torso,holes --out " + dir.file("hard")).code, 0);
  EXPECT_EQ(run("synth --quiet --frames 2 --clutter ghosts --out " + dir.file("ghosts")).code, 2);
  EXPECT_EQ(run("analyze synth:7:2:sequence:clutter=all --quiet --locator auto" + opts).code, 0);
  const Result badUri = run("analyze synth:7:2:clutter=ghosts --quiet" + opts);
  EXPECT_EQ(badUri.code, 1);
  EXPECT_NE(badUri.output.find("ghosts"), std::string::npos) << badUri.output;

  // The centre stage adds the refinement to a copy of the bundle; analyze then uses it.
  const std::string refined = dir.file("refined");
  const Result trained = run("train --stage centre --model " + bundle +
                             " --frames 8 --steps 3 --batch 4 --eval-frames 2 --quiet --json --out " + refined);
  ASSERT_EQ(trained.code, 0) << trained.output;
  EXPECT_TRUE(hv::FileSystem::exists(hv::FileSystem::join(refined, "centre.safetensors")));
  const Result withRefiner = run("analyze synth:1000003:2 --locator auto --out " + dir.file("r.json") + " --model " +
                                 refined + " --device cpu --selector uniform --views 1");
  ASSERT_EQ(withRefiner.code, 0) << withRefiner.output;
  EXPECT_EQ(withRefiner.output.find("has no learned centre refinement"), std::string::npos) << withRefiner.output;
}
