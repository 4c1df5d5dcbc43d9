// Our safetensors code and the error messages of our JSON reading: round trips, and every kind of corrupt
// file rejected with a clear message.
#include "SafetensorsFile.h"
#include "TestData.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Json.h"
#include "nn/ModuleWeights.h"
#include "nn/TeacherConfidenceNet.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <fstream>

using namespace hv;

namespace {

class SafetensorsTest : public ::testing::Test {
 protected:
  test::TempDir dir{"hv_safetensors"};
  std::string file(const std::string& name) const { return dir.file(name); }

  // A file with the given header text and `dataBytes` zero bytes of data.
  std::string craft(const std::string& name, const std::string& header, size_t dataBytes, std::uint64_t claimed = 0) {
    std::ofstream out(file(name), std::ios::binary);
    std::uint64_t n = claimed ? claimed : header.size();
    for (int i = 0; i < 8; ++i, n >>= 8) out.put(static_cast<char>(n & 0xFF));
    out << header << std::string(dataBytes, '\0');
    return file(name);
  }
};

void expectRejected(const std::string& path, const std::string& words) {
  try {
    SafetensorsFile::read(path);
    FAIL() << path << " was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

}  // namespace

// nlohmann-json parses; what we add is that every failure is an hv::Error naming the file and the place.
TEST(Json, ErrorsNameTheFileAndThePlace) {
  try {
    parseJson("{\"views\": 25,\n \"name\": }", "model.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.json: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2, column 10"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(byte 24)"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("[json.exception"), std::string::npos) << e.what();
  }
  for (const char* bad : {"{", "[1,]", "{\"a\":1,\"a\":2}", "01", "\"\\x\"", "1 2", "nul", "{\"a\" 1}", "[1e999]"}) {
    EXPECT_THROW(parseJson(bad, "test"), Error) << bad;
  }
  EXPECT_THROW(parseJson(std::string(65, '[') + std::string(65, ']'), "deep"), Error);
  EXPECT_NO_THROW(parseJson(std::string(64, '[') + std::string(64, ']'), "deep"));

  const Json manifest = parseJson(R"({"views": "many", "cube_mm": [280, 2.5]})", "model.json");
  try {
    readJson("model.json", [&] { return jsonField<int>(manifest, "views"); });
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.json: views: type must be a whole number, but is string"),
              std::string::npos)
        << e.what();
  }
  try {
    readJson("model.json", [&] { return jsonField<std::string>(manifest.at("networks"), "teacher"); });
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.json: key 'networks' not found"), std::string::npos) << e.what();
  }
  EXPECT_EQ(jsonInteger(manifest.at("cube_mm")[0]), 280);
  EXPECT_THROW(readJson("model.json", [&] { return jsonInteger(manifest.at("cube_mm")[1]); }), Error);
  EXPECT_EQ(jsonField<std::string>(manifest, "name", "fallback"), "fallback");
}

TEST_F(SafetensorsTest, RoundTripKeepsValuesAndTypes) {
  const torch::Tensor f = torch::randn({3, 4}), i = torch::full({}, 7, torch::kLong), h = torch::randn({5});
  SafetensorsFile::write(file("a.safetensors"), {{"f", f}, {"count", i}, {"h", h}}, {{"seed", "1"}});
  const SafetensorsFile a = SafetensorsFile::read(file("a.safetensors"));
  EXPECT_TRUE(torch::equal(a.tensor("f"), f));
  EXPECT_EQ(a.tensor("count").item<std::int64_t>(), 7);
  EXPECT_EQ(a.tensor("count").dim(), 0);
  EXPECT_EQ(a.metadata().at("seed"), "1");
  EXPECT_THROW(a.tensor("nope"), Error);
  // Header length is a multiple of 8 and every tensor aligned to its element size.
  std::ifstream in(file("a.safetensors"), std::ios::binary);
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), 8);
  EXPECT_EQ(n % 8, 0u);

  SafetensorsFile::write(file("h.safetensors"), {{"f", f}, {"count", i}}, {}, torch::kHalf);
  const SafetensorsFile half = SafetensorsFile::read(file("h.safetensors"));
  EXPECT_EQ(half.tensor("f").scalar_type(), torch::kHalf);
  EXPECT_EQ(half.tensor("count").scalar_type(), torch::kLong);
  EXPECT_TRUE(torch::allclose(half.tensor("f").to(torch::kFloat), f, 1e-2, 1e-2));
  // A variance over raw mm depth (the student's first batch norm) does not fit F16: it stays F32, exactly.
  const torch::Tensor variance = torch::tensor({2.5e5f, 3.0f, 7.0e4f});
  SafetensorsFile::write(file("v.safetensors"), {{"running_var", variance}, {"f", f}}, {}, torch::kHalf);
  const SafetensorsFile v = SafetensorsFile::read(file("v.safetensors"));
  EXPECT_EQ(v.tensor("running_var").scalar_type(), torch::kFloat);
  EXPECT_TRUE(torch::equal(v.tensor("running_var"), variance));
  EXPECT_EQ(v.tensor("f").scalar_type(), torch::kHalf);
  SafetensorsFile::write(file("b.safetensors"), {{"f", f}}, {}, torch::kBFloat16);
  EXPECT_EQ(SafetensorsFile::read(file("b.safetensors")).tensor("f").scalar_type(), torch::kBFloat16);
}

TEST_F(SafetensorsTest, CorruptFilesAreRejected) {
  SafetensorsFile::write(file("good.safetensors"), {{"w", torch::ones({64})}});
  const auto size = FileSystem::fileSize(file("good.safetensors"));
  test::writeTruncatedCopy(file("good.safetensors"), file("truncated.safetensors"), size - 10);
  expectRejected(file("truncated.safetensors"), "lie outside");
  std::ofstream(file("short.safetensors"), std::ios::binary) << "abc";
  expectRejected(file("short.safetensors"), "too short");
  expectRejected(craft("past.safetensors", "{}", 0, 1 << 20), "runs past the end");
  expectRejected(
      craft(
          "overlap.safetensors",
          R"({"a":{"dtype":"F32","shape":[4],"data_offsets":[0,16]},"b":{"dtype":"F32","shape":[4],"data_offsets":[8,24]}})",
          24),
      "overlap");
  expectRejected(craft("dtype.safetensors", R"({"a":{"dtype":"F64","shape":[2],"data_offsets":[0,16]}})", 16),
                 "unsupported dtype F64");
  expectRejected(craft("shape.safetensors", R"({"a":{"dtype":"F32","shape":[5],"data_offsets":[0,16]}})", 16),
                 "do not hold its shape");
  expectRejected(craft("json.safetensors", R"({"a":{"dtype":"F32",)", 16), "header");
  expectRejected(craft("field.safetensors", R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4],"x":1}})", 4),
                 "unknown field");
  EXPECT_THROW(SafetensorsFile::read(file("missing.safetensors")), Error);
}

// Shapes and header lengths that claim more than the file holds are refused before anything is allocated.
TEST_F(SafetensorsTest, HugeClaimsAreRefusedBeforeAllocating) {
  // 2^32 x 2^32 x 2 wraps to 0 values in 64 bits, which the empty span [0, 0] would hold.
  expectRejected(
      craft("wrap.safetensors", R"({"a":{"dtype":"F32","shape":[4294967296,4294967296,2],"data_offsets":[0,0]}})", 0),
      "claims more values than the file's 0 data bytes hold");
  // 2^31 pixels of an image-like tensor in a file of 16 data bytes.
  expectRejected(
      craft("pixels.safetensors", R"({"a":{"dtype":"F32","shape":[1,1,32768,65536],"data_offsets":[0,16]}})", 16),
      "claims more values");
  // A zero dimension holds no values whatever the others say, and allocates nothing.
  const std::string empty =
      craft("empty.safetensors", R"({"a":{"dtype":"F32","shape":[4294967296,0],"data_offsets":[0,0]}})", 0);
  EXPECT_EQ(SafetensorsFile::read(empty).tensor("a").numel(), 0);
  expectRejected(
      craft("rank.safetensors", R"({"a":{"dtype":"F32","shape":[1,1,1,1,1,1,1,1,1],"data_offsets":[0,4]}})", 4),
      "9 dimensions");
  // A header length of 2^62: refused from the 8 bytes, before the header is read.
  expectRejected(craft("header.safetensors", "{}", 0, std::uint64_t(1) << 62), "runs past the end");
  // Offsets beyond the data, and a tensor whose span runs off the end.
  expectRejected(craft("offset.safetensors", R"({"a":{"dtype":"F32","shape":[4],"data_offsets":[16,32]}})", 16),
                 "lie outside");
  expectRejected(craft("negative.safetensors", R"({"a":{"dtype":"F32","shape":[-4],"data_offsets":[0,16]}})", 16),
                 "negative dimension");
}

TEST_F(SafetensorsTest, LoadingIntoAModuleIsStrict) {
  nn::TeacherConfidenceNet teacher;
  auto state = nn::moduleState(*teacher, "conf_fuse_net.");
  SafetensorsFile::write(file("teacher.safetensors"), state, {}, torch::kHalf);
  nn::TeacherConfidenceNet other;
  EXPECT_EQ(nn::loadModuleState(*other, SafetensorsFile::read(file("teacher.safetensors")), "conf_fuse_net."),
            static_cast<int>(state.size()));
  EXPECT_TRUE(torch::allclose(other->named_parameters()["confidence_net.weight"],
                              teacher->named_parameters()["confidence_net.weight"], 1e-3, 1e-3));

  auto missing = state;
  missing.pop_back();
  SafetensorsFile::write(file("missing.safetensors"), missing);
  EXPECT_THROW(nn::loadModuleState(*other, SafetensorsFile::read(file("missing.safetensors")), "conf_fuse_net."),
               Error);
  auto extra = state;
  extra.emplace_back("conf_fuse_net.extra.weight", torch::ones({2}));
  SafetensorsFile::write(file("extra.safetensors"), extra);
  try {
    nn::loadModuleState(*other, SafetensorsFile::read(file("extra.safetensors")), "conf_fuse_net.");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unexpected tensor 'conf_fuse_net.extra.weight'"), std::string::npos);
  }
  auto reshaped = state;
  reshaped[0].second = torch::ones({3, 3});
  SafetensorsFile::write(file("reshaped.safetensors"), reshaped);
  try {
    nn::loadModuleState(*other, SafetensorsFile::read(file("reshaped.safetensors")), "conf_fuse_net.");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(state[0].first), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shape"), std::string::npos) << e.what();
  }
  auto wrongType = state;
  wrongType[0].second = torch::ones(state[0].second.sizes(), torch::kLong);
  SafetensorsFile::write(file("wrongtype.safetensors"), wrongType);
  EXPECT_THROW(nn::loadModuleState(*other, SafetensorsFile::read(file("wrongtype.safetensors")), "conf_fuse_net."),
               Error);
}
