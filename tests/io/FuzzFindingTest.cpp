// Inputs the fuzz campaign found (tests/fuzz/corpus/<target>/finding-*, docs/testing.md): each once crashed a
// reader, took all memory or leaked; now each is an hv::Error naming the file and the cause.
#include "../core/TestData.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/NyuRecording.h"

#include <gtest/gtest.h>
#include <fstream>
#include <functional>
#include <iterator>

namespace hv {
namespace {

std::string finding(const std::string& target, const std::string& name) {
  return std::string(HV_TEST_DATA_DIR) + "/../fuzz/corpus/" + target + "/" + name;
}

void copyFile(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  ASSERT_TRUE(in) << from;
  std::ofstream(to, std::ios::binary) << in.rdbuf();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The NYU folder as the fuzz target has it: the input as joint_data.mat beside one (undecoded) depth image.
std::string nyuError(const std::string& input) {
  test::TempDir dir("hv_fuzz_nyu");
  std::ofstream(dir.file("depth_1_0000001.png")).close();
  copyFile(finding("nyu", input), dir.file("joint_data.mat"));
  return errorOf([&] { NyuRecording recording(dir.path()); });
}

// libmatio read the dimensions' byte count (2 919 235 600) and allocated 5.8 GB for them before reading any.
TEST(FuzzFinding, NyuDimensionsClaimingGigabytesAreRefusedBeforeLibmatioAllocates) {
  const std::string e = nyuError("finding-dims-claim-5gb.mat");
  EXPECT_NE(e.find("joint_data.mat: the variable at byte 128: its dimensions claim 2919235600 bytes"),
            std::string::npos)
      << e;
}

// Not a MATLAB 5 header: libmatio took it for MATLAB 4 and allocated the 1.7 GB its first matrix claimed.
TEST(FuzzFinding, NyuFilesWithoutAMatlab5HeaderAreRefusedBeforeLibmatioReadsThem) {
  const std::string e = nyuError("finding-not-mat5-huge-alloc.mat");
  EXPECT_NE(e.find("joint_data.mat: not a MATLAB 5 or 7.3 MAT-file"), std::string::npos) << e;
}

}  // namespace
}  // namespace hv
