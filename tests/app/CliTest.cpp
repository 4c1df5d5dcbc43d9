// The handview command line's contract: --version, --help, and exit code 2 for usage errors.
#include "hv/Json.h"
#include "hv/ModelBundle.h"

#include <gtest/gtest.h>
#include <array>
#include <fstream>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {
struct Result {
  int code;
  std::string output;
};
Result run(const std::string& args) {
  const std::string command = std::string(HV_CLI_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}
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
  const std::string dir = ::testing::TempDir() + "hv_cli_bundle";
  hv::ModelBundleInfo info;
  info.name = "cli-test";
  info.backbone = "resnet18";
  hv::ModelBundle::createRandom(info, 3)->save(dir);
  const Result text = run("info " + dir);
  EXPECT_EQ(text.code, 0) << text.output;
  EXPECT_NE(text.output.find("RANDOM, UNTRAINED"), std::string::npos) << text.output;
  const Result json = run("info " + dir + " --json");
  EXPECT_EQ(json.code, 0) << json.output;
  const hv::JsonValue parsed = hv::JsonValue::parse(json.output);
  EXPECT_EQ(parsed.at("joints", "info").asInteger("joints"), 14);
  EXPECT_EQ(parsed.at("backbone", "info").asString("backbone"), "resnet18");
  const Result missing = run("info /nonexistent/bundle");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/bundle"), std::string::npos);
  EXPECT_EQ(run("info").code, 2);
}

TEST(Cli, EvalPrintsTheTableAndJson) {
  const std::string eval = std::string(HV_SHARED_DIR) + "/data/eval/";
  const std::string plot = ::testing::TempDir() + "hv_cli_curves.png";
  const Result r = run("eval --dataset icvl --gt " + eval + "icvl_test_groundtruth_label.txt --pred " + eval +
                       "CVPR18_ICVL_V2V_PoseNet.txt --json --plot " + plot);
  ASSERT_EQ(r.code, 0) << r.output;
  const hv::JsonValue parsed = hv::JsonValue::parse(r.output);
  const auto& method = parsed.at("methods", "eval").asArray("methods").at(0);
  EXPECT_EQ(method.at("frames", "m").asInteger("frames"), 1596);
  EXPECT_EQ(method.at("per_joint_error_mm", "m").asArray("per joint").size(), 16u);
  EXPECT_GT(method.at("success_rate", "m").at("20", "s").asNumber("s20"), 0.5);
  EXPECT_TRUE(std::ifstream(plot).good());
  // Predictions with another joint count: exit 1 naming the file and line; a bad dataset: usage, exit 2.
  const Result mismatch = run("eval --dataset icvl --gt " + eval + "icvl_test_groundtruth_label.txt --pred " + eval +
                              "CVPR18_NYU_V2V_PoseNet.txt");
  EXPECT_EQ(mismatch.code, 1);
  EXPECT_NE(mismatch.output.find("CVPR18_NYU_V2V_PoseNet.txt:1"), std::string::npos) << mismatch.output;
  EXPECT_EQ(run("eval --dataset kinect --gt a --pred b").code, 2);
}
