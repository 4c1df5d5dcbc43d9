// The handview command line's contract: --version, --help, and exit code 2 for usage errors.
#include <gtest/gtest.h>
#include <array>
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
