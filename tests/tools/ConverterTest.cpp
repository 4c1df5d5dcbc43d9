// tools/convert_official_checkpoint.py on checkpoints fabricated with the official keys, loaded back in C++.
#include "../core/TestData.h"
#include "hv/FileSystem.h"
#include "hv/Json.h"
#include "hv/ModelBundle.h"
#include "hv/nn/ModelNetworks.h"
#include "hv/nn/ModuleWeights.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <torch/torch.h>

using namespace hv;

namespace {

class ConverterTest : public ::testing::Test {
 protected:
  test::TempDir temp{"hv_convert"};
  const std::string& dir = temp.path();

  int python(const std::string& args) const {
    const std::string command = std::string(HV_TORCH_PYTHON) + " " + args + " > " + FileSystem::join(dir, "log.txt") + " 2>&1";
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
  ASSERT_EQ(python(std::string(HV_SOURCE_DIR) + "/tests/tools/fabricate_official_checkpoint.py " + HV_SHARED_DIR +
                   "/spec/official_state_dict_keys.txt " + dir),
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
    EXPECT_EQ(bundle->info().source.at("kind", "source").asString("kind"), "official-checkpoint");

    std::map<std::string, torch::Tensor> loaded;
    for (auto& [k, v] : nn::moduleState(*bundle->networks().a2j, "a2j.")) loaded[k] = v;
    for (auto& [k, v] : nn::moduleState(*bundle->networks().teacher, "conf_fuse_net.")) loaded[k] = v;
    for (auto& [k, v] : nn::moduleState(*bundle->networks().student, "")) loaded[k] = v;
    std::ifstream in(FileSystem::join(dir, "expected.json"));
    const JsonValue expected = JsonValue::parse(std::string(std::istreambuf_iterator<char>(in), {}));
    int compared = 0;
    for (const auto& [key, value] : expected.asObject("expected")) {
      ASSERT_TRUE(loaded.count(key)) << key;
      const torch::Tensor t = loaded[key].to(torch::kDouble);
      const double sum = value.at("sum", key).asNumber(key);
      const double tolerance = half ? 1e-3 * (std::abs(sum) + t.numel()) : 1e-6 * (std::abs(sum) + t.numel());
      EXPECT_NEAR(t.sum().item<double>(), sum, tolerance) << key;
      if (t.numel()) {
        EXPECT_NEAR(t.flatten()[0].item<double>(), value.at("first", key).asNumber(key), half ? 2e-3 : 1e-7) << key;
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
                                 << marker << "',))\n"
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
