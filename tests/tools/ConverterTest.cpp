// tools/convert_official_checkpoint.py on checkpoints fabricated with the official keys, loaded back in C++.
#include "../core/TestData.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "nn/ModelNetworks.h"
#include "nn/ModuleWeights.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace hv;

namespace {

class ConverterTest : public ::testing::Test {
 protected:
  test::TempDir temp{"hv_convert"};
  const std::string& dir = temp.path();

  int python(const std::string& args) const {
    const std::string command =
        std::string(HV_TORCH_PYTHON) + " " + args + " > " + FileSystem::join(dir, "log.txt") + " 2>&1";
    return WEXITSTATUS(std::system(command.c_str()));
  }
  std::string log() const {
    std::ifstream in(FileSystem::join(dir, "log.txt"));
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::string converter() const { return std::string(HV_SOURCE_DIR) + "/tools/convert_official_checkpoint.py"; }
};

}  // namespace

TEST_F(ConverterTest, OfficialCheckpointsBecomeALoadableBundle) {
  ASSERT_EQ(python(std::string(HV_SOURCE_DIR) + "/tests/tools/fabricate_official_checkpoint.py " +
                   test::dataPath("official/state_dict_keys.txt") + " " + dir),
            0)
      << log();
  for (bool half : {false, true}) {
    const std::string out = FileSystem::join(dir, half ? "half" : "full");
    ASSERT_EQ(python(converter() + " --teacher " + FileSystem::join(dir, "teacher.pth") + " --student " +
                     FileSystem::join(dir, "student.pth") + " --dataset nyu --out " + out + (half ? " --half" : "")),
              0)
        << log();
    // Strict loading: zero missing and zero unexpected tensors, or load() throws.
    std::shared_ptr<ModelBundle> bundle;
    ASSERT_NO_THROW(bundle = ModelBundle::load(out)) << out;
    EXPECT_EQ(bundle->info().backbone, "resnet50");
    EXPECT_FALSE(bundle->info().randomWeights);
    EXPECT_EQ(bundle->info().source.at("kind").get<std::string>(), "official-checkpoint");

    std::map<std::string, torch::Tensor> loaded;
    for (auto& [k, v] : nn::moduleState(*bundle->networks().a2j, "a2j.")) loaded[k] = v;
    for (auto& [k, v] : nn::moduleState(*bundle->networks().teacher, "conf_fuse_net.")) loaded[k] = v;
    for (auto& [k, v] : nn::moduleState(*bundle->networks().student, "")) loaded[k] = v;
    std::ifstream in(FileSystem::join(dir, "expected.json"));
    const Json expected = Json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
    int compared = 0;
    for (const auto& [key, value] : expected.items()) {
      ASSERT_TRUE(loaded.count(key)) << key;
      const torch::Tensor t = loaded[key].to(torch::kDouble);
      const double sum = value.at("sum").get<double>();
      const double tolerance = half ? 1e-3 * (std::abs(sum) + t.numel()) : 1e-6 * (std::abs(sum) + t.numel());
      EXPECT_NEAR(t.sum().item<double>(), sum, tolerance) << key;
      if (t.numel()) {
        EXPECT_NEAR(t.flatten()[0].item<double>(), value.at("first").get<double>(), half ? 2e-3 : 1e-7) << key;
      }
      ++compared;
    }
    EXPECT_GT(compared, 20);
  }
  EXPECT_NE(python(converter() + " --teacher " + FileSystem::join(dir, "teacher.pth") + " --dataset icvl --out " +
                   FileSystem::join(dir, "icvl")),
            0);
  EXPECT_NE(log().find("joints"), std::string::npos) << log();
}

TEST_F(ConverterTest, CodeInAPickleNeverRuns) {
  const std::string marker = FileSystem::join(dir, "pwned");
  std::ofstream(FileSystem::join(dir, "evil.py")) << "import os, torch\n"
                                                     "class Evil:\n"
                                                     "    def __reduce__(self):\n"
                                                     "        return (os.system, ('touch "
                                                  << marker
                                                  << "',))\n"
                                                     "torch.save({'model_state_dict': {'a2j.x': Evil()}}, '"
                                                  << FileSystem::join(dir, "evil.pth") << "')\n";
  ASSERT_EQ(python(FileSystem::join(dir, "evil.py")), 0) << log();
  ASSERT_FALSE(FileSystem::exists(marker));
  EXPECT_EQ(python(converter() + " --teacher " + FileSystem::join(dir, "evil.pth") + " --dataset nyu --out " +
                   FileSystem::join(dir, "out")),
            1);
  EXPECT_FALSE(FileSystem::exists(marker)) << "the pickle's code ran";
  EXPECT_NE(log().find("safely"), std::string::npos) << log();
  EXPECT_EQ(python(converter() + " --help"), 0);
  EXPECT_NE(log().find("weights_only=True"), std::string::npos);
}

#ifdef HV_CLI_BINARY
// `handview convert` wraps the script: the bundle is loaded back before it is kept, an existing bundle is
// replaced only with --force and never by a conversion that fails, and every failure names its cause.
TEST_F(ConverterTest, HandviewConvertKeepsWhatIsAlreadySaved) {
  ASSERT_EQ(python(std::string(HV_SOURCE_DIR) + "/tests/tools/fabricate_official_checkpoint.py " +
                   test::dataPath("official/state_dict_keys.txt") + " " + dir),
            0)
      << log();
  // The CLI must find a python with torch by itself when $HANDVIEW_PYTHON names the one the tests use.
  const auto handview = [&](const std::string& args) {
    return WEXITSTATUS(std::system((std::string("HANDVIEW_PYTHON=") + HV_TORCH_PYTHON + " " + HV_CLI_BINARY +
                                    " convert " + args + " > " + FileSystem::join(dir, "log.txt") + " 2>&1")
                                       .c_str()));
  };
  const std::string teacher = FileSystem::join(dir, "teacher.pth"), student = FileSystem::join(dir, "student.pth");
  const std::string out = FileSystem::join(dir, "bundle dir");  // a space: no shell between the CLI and python
  ASSERT_EQ(
      handview("--teacher " + teacher + " --student " + student + " --dataset nyu --half --json --out '" + out + "'"),
      0)
      << log();
  EXPECT_NE(log().find("\"joints\": 14"), std::string::npos) << log();
  ASSERT_NO_THROW(ModelBundle::load(out));
  const std::uint64_t size = FileSystem::fileSize(FileSystem::join(out, "teacher.safetensors"));

  EXPECT_EQ(handview("--teacher " + teacher + " --dataset nyu --out '" + out + "'"), 1);
  EXPECT_NE(log().find("--force"), std::string::npos) << log();
  std::ofstream(FileSystem::join(dir, "broken.pth")) << "not a zip";
  EXPECT_EQ(handview("--teacher " + FileSystem::join(dir, "broken.pth") + " --dataset nyu --force --out '" + out + "'"),
            1);
  EXPECT_NE(log().find("broken.pth"), std::string::npos) << log();
  EXPECT_NO_THROW(ModelBundle::load(out)) << "a failed conversion must leave the old bundle";
  EXPECT_EQ(FileSystem::fileSize(FileSystem::join(out, "teacher.safetensors")), size);
  ASSERT_EQ(handview("--teacher " + teacher + " --dataset nyu --force --out '" + out + "/'"), 0) << log();
  EXPECT_FALSE(ModelBundle::load(out)->info().hasStudent);
  EXPECT_GT(FileSystem::fileSize(FileSystem::join(out, "teacher.safetensors")), size);  // F32 now

  EXPECT_EQ(handview("--teacher " + FileSystem::join(dir, "missing.pth") + " --dataset nyu --out " +
                     FileSystem::join(dir, "x")),
            1);
  EXPECT_NE(log().find("missing.pth: no such checkpoint file"), std::string::npos) << log();
  EXPECT_EQ(
      handview("--teacher " + teacher + " --dataset nyu --python /no/such/python --out " + FileSystem::join(dir, "x")),
      1);
  EXPECT_NE(log().find("/no/such/python"), std::string::npos) << log();
  EXPECT_EQ(handview("--teacher " + teacher + " --dataset nyu --out " + dir), 1);  // a folder of other files
  EXPECT_NE(log().find("not empty and not a model bundle"), std::string::npos) << log();
  EXPECT_TRUE(FileSystem::isFile(teacher));
  EXPECT_EQ(handview("--teacher " + teacher + " --dataset msra --out " + FileSystem::join(dir, "x")), 2);
}
#endif
