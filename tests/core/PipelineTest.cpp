// The pipeline and model bundles on small random models: official parameter names, the two inference
// paths agreeing, the fusion rules, and bundle validation.
#include "TestData.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/core/TrainingSet.h"
#include "nn/ModelNetworks.h"
#include "nn/ModuleWeights.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

using namespace hv;

namespace {

// key -> shape text "(a, b)" of one section of tests/data/official/state_dict_keys.txt.
std::map<std::string, std::string> officialKeys(const std::string& sectionStart) {
  std::ifstream in(test::dataPath("official/state_dict_keys.txt"));
  std::map<std::string, std::string> keys;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind(sectionStart, 0) == 0) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.empty() || line[0] == '#') {
      if (!keys.empty()) break;
      continue;
    }
    std::istringstream fields(line);
    std::string key, shape;
    std::getline(fields, key, '\t');
    std::getline(fields, shape, '\t');
    keys[key] = shape;
  }
  return keys;
}

std::string shapeText(const torch::Tensor& t) {
  std::string s = "(";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
  return s + (t.dim() == 1 ? ",)" : ")");
}

std::shared_ptr<ModelBundle> smallBundle() {
  ModelBundleInfo info;
  info.name = "test-resnet18";
  info.backbone = "resnet18";
  return ModelBundle::createRandom(info, 7);
}

HandCrop blobCrop() {
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  test::BlobScene scene;
  scene.centreMm = {10, 20, 480};
  const DepthFrame frame = test::renderBlobScene(scene, K);
  return HandCrop::fromFrame(frame, HandLocator().locate(frame), Eigen::Vector3d::Constant(280));
}

double maxDifference(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

PipelineOptions onCuda(Precision precision = Precision::Float32, bool channelsLast = false, bool graphs = false,
                       bool fused = false) {
  PipelineOptions o;
  o.device = Device::Cuda;
  o.precision = precision;
  o.channelsLast = channelsLast;
  o.cudaGraphs = graphs;
  o.fusedConvolutions = fused;
  return o;
}

}  // namespace

TEST(ModelNetworks, ParameterNamesAreTheOfficialKeys) {
  ModelBundleInfo info;  // resnet50, NYU, as the official teacher
  info.hasStudent = true;
  const auto bundle = ModelBundle::createRandom(info, 1);
  auto ours = nn::moduleState(*bundle->networks().a2j, "a2j.");
  const auto conf = nn::moduleState(*bundle->networks().teacher, "conf_fuse_net.");
  ours.insert(ours.end(), conf.begin(), conf.end());
  const auto official = officialKeys("# MultiviewA2J");
  ASSERT_GT(official.size(), 400u);
  EXPECT_EQ(ours.size(), official.size());
  for (const auto& [name, tensor] : ours) {
    const auto it = official.find(name);
    ASSERT_NE(it, official.end()) << "not an official key: " << name;
    EXPECT_EQ(shapeText(tensor), it->second) << name;
  }
  const auto student = nn::moduleState(*bundle->networks().student, "");
  const auto officialStudent = officialKeys("# ConfNet student");
  EXPECT_EQ(student.size(), officialStudent.size());
  for (const auto& [name, tensor] : student) {
    const auto it = officialStudent.find(name);
    ASSERT_NE(it, officialStudent.end()) << "not an official key: " << name;
    EXPECT_EQ(shapeText(tensor), it->second) << name;
  }
  // ICVL (16 joints) differs only in the three head outputs.
  ModelBundleInfo icvl = info;
  icvl.jointLayout = "icvl16";
  icvl.hasStudent = false;
  const auto icvlBundle = ModelBundle::createRandom(icvl, 1);
  const auto heads = icvlBundle->networks().a2j->named_parameters();
  EXPECT_EQ(shapeText(heads["regressionModel.output.weight"]), "(512, 256, 3, 3)");
  EXPECT_EQ(shapeText(heads["classificationModel.output.bias"]), "(256,)");
}

TEST(Pipeline, EstimateAgreesWithAnalyzeAndSelect) {
  const Pipeline pipeline(smallBundle());
  const HandCrop crop = blobCrop();
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  const FrameAnalysis analysis = pipeline.analyze(crop, K);
  ASSERT_EQ(analysis.views.size(), 25u);
  ASSERT_EQ(analysis.studentLogits.size(), 25u);
  ASSERT_EQ(analysis.renderedViewsMm.size(), 25u * 176 * 176);
  for (Selector selector : {Selector::Student, Selector::Uniform}) {
    for (int n : {1, 3, 9, 15, 25}) {
      for (Fusion fusion : {Fusion::Confidence, Fusion::Mean}) {
        SelectionOptions options;
        options.selector = selector;
        options.views = n;
        options.fusion = fusion;
        const Estimate fromAnalysis = select(analysis, options);
        const Estimate direct = pipeline.estimate(crop, K, options);
        EXPECT_EQ(fromAnalysis.views, direct.views);
        EXPECT_LT(maxDifference(fromAnalysis.xyzMm, direct.xyzMm), 1e-4)
            << selectorName(selector) << "-" << n << " " << fusionName(fusion);
        EXPECT_NEAR(std::accumulate(direct.weights.begin(), direct.weights.end(), 0.0), 1.0, 1e-12);
      }
    }
  }
}

TEST(Pipeline, FusionRules) {
  const Pipeline pipeline(smallBundle());
  const FrameAnalysis analysis = pipeline.analyze(blobCrop(), CameraIntrinsics::preset(Dataset::Nyu));
  SelectionOptions options;
  options.selector = Selector::Uniform;
  options.views = 25;
  options.fusion = Fusion::Mean;
  Eigen::MatrixX3d mean = Eigen::MatrixX3d::Zero(14, 3);
  for (const ViewJoints& v : analysis.views) mean += v.xyzMm / 25.0;
  EXPECT_LT(maxDifference(select(analysis, options).xyzMm, mean), 1e-9);

  options.views = 1;
  options.fusion = Fusion::Confidence;
  const Estimate single = select(analysis, options);
  EXPECT_EQ(single.views, std::vector<int>{12});
  EXPECT_EQ(single.weights, std::vector<double>{1.0});
  EXPECT_LT(maxDifference(single.xyzMm, analysis.views[12].xyzMm), 1e-12);

  for (Selector s : {Selector::Teacher, Selector::Student, Selector::Random}) {
    options.selector = s;
    options.views = 5;
    options.randomSeed = 3;
    const Estimate e = select(analysis, options);
    EXPECT_EQ(e.views.size(), 5u);
    EXPECT_NEAR(std::accumulate(e.weights.begin(), e.weights.end(), 0.0), 1.0, 1e-12);
    if (s != Selector::Random) {
      const auto& logits = s == Selector::Teacher ? analysis.teacherLogits : analysis.studentLogits;
      for (size_t k = 1; k < e.views.size(); ++k) EXPECT_GE(logits[e.views[k - 1]], logits[e.views[k]]);
      EXPECT_GE(e.weights[0], e.weights[4]);
    }
  }
  options.selector = Selector::Uniform;
  options.views = 4;
  EXPECT_THROW(select(analysis, options), Error);
  options.selector = Selector::Teacher;
  options.views = 26;
  EXPECT_THROW(select(analysis, options), Error);
  // The uniform subsets' teacher logits are the teacher run on those views only.
  EXPECT_EQ(analysis.uniformTeacherLogits.at(25), analysis.teacherLogits);
  EXPECT_EQ(analysis.uniformTeacherLogits.at(3).size(), 3u);
}

// Started and finished batches are estimateBatch in two halves, on the CPU too (where startBatch does the
// work); a batch is finished once.
TEST(Pipeline, StartedAndFinishedBatchesAreEstimateBatch) {
  PipelineOptions inFlight;
  inFlight.batchesInFlight = 2;
  const Pipeline pipeline(smallBundle(), inFlight);
  const std::vector<HandCrop> crops = {blobCrop(), blobCrop()};
  const std::vector<CameraIntrinsics> cameras(2, CameraIntrinsics::preset(Dataset::Nyu));
  SelectionOptions options;
  options.selector = Selector::Student;
  options.views = 3;
  const std::vector<Estimate> reference = pipeline.estimateBatch(crops, cameras, options);
  PipelineOptions none;
  none.batchesInFlight = 0;
  EXPECT_THROW(Pipeline(smallBundle(), none), Error);
  EXPECT_EQ(pipeline.options().batchesInFlight, 2);
  EXPECT_EQ(pipeline.batchesInFlight(), 1);  // the CPU finishes each batch as it starts it
  BatchInFlight first = pipeline.startBatch(crops, cameras, options);
  BatchInFlight second = pipeline.startBatch({crops[0]}, {cameras[0]}, options);
  EXPECT_TRUE(first.pending());
  const std::vector<Estimate> b = pipeline.finishBatch(second);
  const std::vector<Estimate> a = pipeline.finishBatch(first);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_FALSE(first.pending());
  for (size_t f = 0; f < 2; ++f) {
    EXPECT_EQ(a[f].views, reference[f].views);
    EXPECT_EQ(maxDifference(a[f].xyzMm, reference[f].xyzMm), 0.0);
  }
  EXPECT_EQ(maxDifference(b[0].xyzMm, reference[0].xyzMm), 0.0);
  EXPECT_THROW(pipeline.finishBatch(first), Error);
}

TEST(ModelBundle, SaveLoadAndValidation) {
  const test::TempDir temp("hv_bundle");
  const std::string dir = temp.file("bundle");
  const auto bundle = smallBundle();
  bundle->save(dir, /*halfPrecision=*/false);
  const auto loaded = ModelBundle::load(dir);
  EXPECT_EQ(loaded->info().backbone, "resnet18");
  EXPECT_TRUE(loaded->info().randomWeights);
  const HandCrop crop = blobCrop();
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  const FrameAnalysis a = Pipeline(bundle).analyze(crop, K), b = Pipeline(loaded).analyze(crop, K);
  EXPECT_EQ(a.teacherLogits, b.teacherLogits);
  EXPECT_EQ(a.studentLogits, b.studentLogits);
  EXPECT_LT(maxDifference(a.views[3].xyzMm, b.views[3].xyzMm), 1e-9);

  EXPECT_NO_THROW(loaded->checkLayout("nyu14", "rec"));
  try {
    loaded->checkLayout("icvl16", "recording.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("16 joints"), std::string::npos) << e.what();
  }
  // Broken bundles: unknown backbone, missing weights, unknown field.
  std::string manifest;
  {
    std::ifstream in(FileSystem::join(dir, "model.json"));
    manifest.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto rewrite = [&](const std::string& from, const std::string& to) {
    std::string text = manifest;
    text.replace(text.find(from), from.size(), to);
    std::ofstream(FileSystem::join(dir, "model.json")) << text;
  };
  auto expectError = [&](const std::string& words) {
    try {
      ModelBundle::load(dir);
      FAIL() << "accepted a bundle that should fail with: " << words;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  rewrite("\"resnet18\"", "\"resnet101\"");
  expectError("unknown backbone 'resnet101'");
  rewrite("\"name\"", "\"colour\": 1, \"name\"");
  expectError("unknown field 'colour'");
  rewrite("\"nyu14\"", "\"mano\"");
  expectError("unknown joint layout");
  {
    Json json = parseJson(manifest, "model.json");
    json["cube_mm"] = {1e9, 250, 250};  // out of range: no hand's crop
    std::ofstream(FileSystem::join(dir, "model.json")) << json.dump(2);
    expectError("model.json: cube_mm 1000000000.000000 is no hand's (at most 2000 mm)");
    json["cube_mm"] = {250, "250", 250};  // wrong type
    std::ofstream(FileSystem::join(dir, "model.json")) << json.dump(2);
    expectError("model.json: cube_mm");
  }
  std::ofstream(FileSystem::join(dir, "model.json")) << manifest;
  FileSystem::remove(FileSystem::join(dir, "student.safetensors"));
  expectError("student.safetensors");
  FileSystem::removeAll(dir);
  expectError("model.json");
}

// Runs on the GPU machine: the CUDA pipeline (fp32, TF32 off) against the CPU one.
TEST(Pipeline, CudaAgreesWithCpu) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  at::globalContext().setAllowTF32CuDNN(false);
  at::globalContext().setAllowTF32CuBLAS(false);
  ModelBundleInfo info;  // the paper's ResNet-50
  const auto cpuBundle = ModelBundle::createRandom(info, 11), gpuBundle = ModelBundle::createRandom(info, 11);
  const HandCrop crop = blobCrop();
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  const FrameAnalysis cpu = Pipeline(cpuBundle).analyze(crop, K);
  const FrameAnalysis gpu = Pipeline(gpuBundle, onCuda()).analyze(crop, K);
  EXPECT_EQ(cpu.renderedViewsMm, gpu.renderedViewsMm);
  double worst = 0;
  for (int v = 0; v < 25; ++v) worst = std::max(worst, maxDifference(cpu.views[v].xyzMm, gpu.views[v].xyzMm));
  std::cout << "CUDA vs CPU per-view joints: largest difference " << worst << " mm\n";
  EXPECT_LT(worst, 0.05);
  for (Selector s : {Selector::Uniform, Selector::Teacher, Selector::Student}) {
    SelectionOptions options;
    options.selector = s;
    options.views = s == Selector::Uniform ? 25 : 3;
    const double d = maxDifference(select(cpu, options).xyzMm, select(gpu, options).xyzMm);
    std::cout << "CUDA vs CPU fused " << selectorName(s) << ": " << d << " mm\n";
    EXPECT_LT(d, 0.05);
  }
}

namespace hv {
namespace {

// The paper's ResNet-50 model with random weights, for the synthetic hand's 21 joints.
std::shared_ptr<ModelBundle> randomHandView21Bundle(std::uint64_t seed) {
  ModelBundleInfo info;
  info.jointLayout = JointLayout::handView21().name;
  return ModelBundle::createRandom(info, seed);
}

std::vector<HandCrop> syntheticCrops(int count, std::vector<CameraIntrinsics>& cameras) {
  SyntheticRecordingOptions o;
  o.frames = count;
  o.seed = 21;
  const TrainingSet set = TrainingSet::fromSynthetic(SyntheticRecording(o), Eigen::Vector3d::Constant(280), 0, count);
  std::vector<HandCrop> crops;
  for (size_t i = 0; i < set.size(); ++i) {
    crops.push_back(set[i].crop);
    cameras.push_back(set[i].intrinsics);
  }
  return crops;
}

}  // namespace

// Runs on the GPU machine: the batched path (one render launch, one A2J batch, selection and fusion on
// the GPU) against estimate() frame by frame, fp32; and what bf16 changes.
TEST(Pipeline, BatchedCudaPathAgreesWithPerFrameEstimates) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  at::globalContext().setAllowTF32CuDNN(false);
  at::globalContext().setAllowTF32CuBLAS(false);
  const auto bundle = randomHandView21Bundle(5);
  std::vector<CameraIntrinsics> cameras;
  const std::vector<HandCrop> crops = syntheticCrops(6, cameras);
  ASSERT_GE(crops.size(), 4u);
  const Pipeline fp32(bundle, onCuda());
  const Pipeline bf16(bundle, onCuda(Precision::BFloat16));
  for (auto [selector, views] :
       {std::pair{Selector::Uniform, 3}, std::pair{Selector::Uniform, 25}, std::pair{Selector::Teacher, 3},
        std::pair{Selector::Student, 3}, std::pair{Selector::Student, 15}}) {
    SelectionOptions options;
    options.selector = selector;
    options.views = views;
    const std::vector<Estimate> batched = fp32.estimateBatch(crops, cameras, options);
    const std::vector<Estimate> half = bf16.estimateBatch(crops, cameras, options);
    ASSERT_EQ(batched.size(), crops.size());
    double worst = 0, halfMean = 0;
    for (size_t f = 0; f < crops.size(); ++f) {
      const Estimate single = fp32.estimate(crops[f], cameras[f], options);
      EXPECT_EQ(batched[f].views, single.views) << selectorName(selector) << " frame " << f;
      worst = std::max(worst, maxDifference(batched[f].xyzMm, single.xyzMm));
      halfMean += (half[f].xyzMm - batched[f].xyzMm).rowwise().norm().mean() / crops.size();
    }
    std::cout << "batched vs per-frame " << selectorName(selector) << "-" << views << ": " << worst
              << " mm; bf16 vs fp32 (random weights): " << halfMean << " mm mean\n";
    EXPECT_LT(worst, 0.05);
  }
}

// Runs on the GPU machine: estimateBatch captures each batch shape as a CUDA graph and replays it. A
// replay must see new inputs (a second batch of the same shape), give back exactly what the first
// replay of a batch gave, and agree with the same kernels run eagerly.
TEST(Pipeline, CudaGraphReplaysAgreeWithEagerKernels) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  const auto bundle = randomHandView21Bundle(7);
  std::vector<CameraIntrinsics> cameras;
  const std::vector<HandCrop> crops = syntheticCrops(6, cameras);
  ASSERT_GE(crops.size(), 6u);
  const std::vector<HandCrop> a(crops.begin(), crops.begin() + 3), b(crops.begin() + 3, crops.begin() + 6);
  const std::vector<CameraIntrinsics> ka(cameras.begin(), cameras.begin() + 3),
      kb(cameras.begin() + 3, cameras.begin() + 6);
  const Pipeline graphs(bundle, onCuda(Precision::BFloat16, true, true));
  ASSERT_TRUE(graphs.cudaGraphs());
  const Pipeline eager(bundle, onCuda(Precision::BFloat16, true));  // graphs off: the default
  for (auto [selector, views] :
       {std::pair{Selector::Uniform, 25}, std::pair{Selector::Teacher, 3}, std::pair{Selector::Student, 3}}) {
    SelectionOptions options;
    options.selector = selector;
    options.views = views;
    const std::vector<Estimate> first = graphs.estimateBatch(a, ka, options);  // captures
    const std::vector<Estimate> other = graphs.estimateBatch(b, kb, options);  // replays on new inputs
    const std::vector<Estimate> again = graphs.estimateBatch(a, ka, options);
    const std::vector<Estimate> reference = eager.estimateBatch(b, kb, options);
    double worst = 0, moved = 0;
    for (size_t f = 0; f < a.size(); ++f) {
      EXPECT_EQ(maxDifference(first[f].xyzMm, again[f].xyzMm), 0.0) << selectorName(selector) << " frame " << f;
      EXPECT_EQ(other[f].views, reference[f].views);
      worst = std::max(worst, maxDifference(other[f].xyzMm, reference[f].xyzMm));
      moved = std::max(moved, maxDifference(other[f].xyzMm, first[f].xyzMm));
    }
    std::cout << "CUDA graph vs eager " << selectorName(selector) << "-" << views << ": " << worst << " mm\n";
    EXPECT_LT(worst, 0.01);
    EXPECT_GT(moved, 1.0);  // the second batch's own hands, not the captured first batch replayed
    // Smaller batches replay the 3-frame graph padded with their last frame: the same kernels on the same
    // rows, so the same numbers as the full batch's, and no padding row comes back.
    for (size_t count : {size_t{2}, size_t{1}}) {
      const std::vector<HandCrop> part(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(count));
      const std::vector<CameraIntrinsics> partCameras(kb.begin(), kb.begin() + static_cast<std::ptrdiff_t>(count));
      const std::vector<Estimate> padded = graphs.estimateBatch(part, partCameras, options);
      ASSERT_EQ(padded.size(), count);
      for (size_t f = 0; f < count; ++f) {
        EXPECT_EQ(padded[f].views, other[f].views);
        EXPECT_EQ(maxDifference(padded[f].xyzMm, other[f].xyzMm), 0.0) << selectorName(selector) << " batch " << count;
      }
    }
  }
  // Moving the weights (back to NCHW order here) must not leave a graph reading their old memory: the
  // next batch is captured afresh and gives the same pose up to the kernels' rounding.
  // A pipeline made on the same bundle lays its weights out afresh, under the other pipelines' feet.
  const std::vector<Estimate> nhwc = eager.estimateBatch(b, kb, SelectionOptions());
  { const Pipeline nchwLayout(bundle, onCuda(Precision::BFloat16, false)); }
  const std::vector<Estimate> nchw = graphs.estimateBatch(b, kb, SelectionOptions());
  for (size_t f = 0; f < b.size(); ++f) EXPECT_LT(maxDifference(nchw[f].xyzMm, nhwc[f].xyzMm), 0.05);
}

// Runs on the GPU machine: setFusedConvolutions (batch norms folded, cuDNN's fused convolution kernels)
// against the networks' own modules, with batch-norm statistics as a trained network has them (a random
// bundle's are the identity, which would hide a wrong fold), eagerly and in a captured graph. fp32 means
// fp32 here: with TF32 (LibTorch's default for cuDNN) the two sets of kernels round differently, and a
// random teacher's near-tied logits then swap views (seen on an H200: 3 of 6 frames).
TEST(Pipeline, CudaFusedConvolutionsAgreeWithTheModules) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  at::globalContext().setAllowTF32CuDNN(false);
  at::globalContext().setAllowTF32CuBLAS(false);
  const auto bundle = randomHandView21Bundle(9);
  {
    torch::NoGradGuard noGrad;
    torch::manual_seed(9);
    nn::ModelNetworks& nets = bundle->networks();
    for (torch::nn::Module* net :
         {static_cast<torch::nn::Module*>(nets.a2j.get()), static_cast<torch::nn::Module*>(nets.student.get())}) {
      for (const auto& m : net->modules()) {
        auto* bn = dynamic_cast<torch::nn::BatchNorm2dImpl*>(m.get());
        if (!bn) continue;
        const std::int64_t c = bn->running_mean.size(0);
        bn->running_mean.copy_(torch::randn({c}) * 0.1);
        bn->running_var.copy_(torch::rand({c}) + 0.5);
        bn->weight.copy_(torch::rand({c}) * 0.4 + 0.8);
        bn->bias.copy_(torch::randn({c}) * 0.1);
      }
    }
  }
  std::vector<CameraIntrinsics> cameras;
  const std::vector<HandCrop> crops = syntheticCrops(6, cameras);
  ASSERT_GE(crops.size(), 4u);
  for (Precision precision : {Precision::Float32, Precision::Float16, Precision::BFloat16}) {
    const Pipeline modules(bundle, onCuda(precision, true));
    for (bool graphs : {false, true}) {
      const Pipeline fused(bundle, onCuda(precision, true, graphs, true));
      ASSERT_TRUE(fused.fusedConvolutions());
      for (auto [selector, views] :
           {std::pair{Selector::Uniform, 25}, std::pair{Selector::Teacher, 3}, std::pair{Selector::Student, 3}}) {
        SelectionOptions options;
        options.selector = selector;
        options.views = views;
        const std::vector<Estimate> reference = modules.estimateBatch(crops, cameras, options);
        const std::vector<Estimate> ours = fused.estimateBatch(crops, cameras, options);
        const std::vector<Estimate> again = fused.estimateBatch(crops, cameras, options);  // a replay, with graphs
        double worst = 0, mean = 0;
        int sameViews = 0;
        for (size_t f = 0; f < crops.size(); ++f) {
          EXPECT_EQ(maxDifference(ours[f].xyzMm, again[f].xyzMm), 0.0);
          sameViews += ours[f].views == reference[f].views;
          worst = std::max(worst, maxDifference(ours[f].xyzMm, reference[f].xyzMm));
          mean += (ours[f].xyzMm - reference[f].xyzMm).rowwise().norm().mean() / crops.size();
        }
        std::cout << "fused vs modules, " << precisionName(precision) << (graphs ? ", graphs " : ", eager ")
                  << selectorName(selector) << "-" << views << ": " << mean << " mm mean, " << worst << " mm worst, "
                  << sameViews << "/" << crops.size() << " frames with the same views\n";
        if (precision == Precision::Float32) {
          EXPECT_EQ(sameViews, static_cast<int>(crops.size()));
          EXPECT_LT(worst, 0.05);
        } else if (selector != Selector::Teacher) {
          EXPECT_LT(mean, 0.05);
        }  // A random teacher's logits are near ties that half precision reorders: scripts/gpu-check.sh
           // checks the teacher's bound with trained weights.
      }
    }
  }
}

// Runs on the GPU machine: a batch that overflows fp16 (the stem's weights scaled up 10^6 here; a depth
// range unlike the training data's could do it) runs again in fp32 instead of coming back NaN.
TEST(Pipeline, CudaFp16OverflowRerunsInFp32) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  const auto bundle = randomHandView21Bundle(11);
  {
    torch::NoGradGuard noGrad;
    bundle->networks().a2j->named_parameters()["Backbone.model.conv1.weight"].mul_(1e6);
  }
  std::vector<CameraIntrinsics> cameras;
  const std::vector<HandCrop> crops = syntheticCrops(3, cameras);
  SelectionOptions options;
  options.selector = Selector::Uniform;
  options.views = 3;
  options.fusion = Fusion::Mean;
  for (bool fused : {false, true}) {
    const Pipeline fp16(bundle, onCuda(Precision::Float16, false, false, fused));
    const Pipeline fp32(bundle, onCuda(Precision::Float32, false, false, fused));
    const std::vector<Estimate> half = fp16.estimateBatch(crops, cameras, options);
    const std::vector<Estimate> full = fp32.estimateBatch(crops, cameras, options);
    for (size_t f = 0; f < crops.size(); ++f) {
      ASSERT_TRUE(half[f].xyzMm.allFinite()) << "fused " << fused << " frame " << f;
      EXPECT_LT(maxDifference(half[f].xyzMm, full[f].xyzMm), 1e-5 * full[f].xyzMm.cwiseAbs().maxCoeff())
          << "fused " << fused << " frame " << f;
    }
  }
}

// Runs on the GPU machine: a batch far beyond any card's memory (32 768 frames x 25 views: the rendered
// views alone are 100 GB as int32) is a GpuMemoryError naming the batch, not LibTorch's raw error, and the
// pipeline stays usable: graphs and cached memory were given back, and a small batch gives what it gave
// before (recaptured; cuDNN keeps its algorithm choices).
TEST(Pipeline, CudaBatchBeyondTheGpuMemoryIsAGpuMemoryError) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  const auto bundle = randomHandView21Bundle(12);
  std::vector<CameraIntrinsics> cameras;
  const std::vector<HandCrop> crops = syntheticCrops(2, cameras);
  SelectionOptions options;
  options.selector = Selector::Uniform;
  options.views = 25;
  const Pipeline pipeline(bundle, onCuda(Precision::Float16, false, true, true));
  const std::vector<Estimate> before = pipeline.estimateBatch(crops, cameras, options);
  const std::vector<HandCrop> huge(32768, crops[0]);
  const std::vector<CameraIntrinsics> hugeCameras(huge.size(), cameras[0]);
  try {
    pipeline.estimateBatch(huge, hugeCameras, options);
    FAIL() << "a batch of 32768 frames fitted";
  } catch (const GpuMemoryError& e) {
    std::printf("GpuMemoryError: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("32768 frames"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("Exception raised from"), std::string::npos) << e.what();
  }
  const std::vector<Estimate> after = pipeline.estimateBatch(crops, cameras, options);
  for (size_t f = 0; f < crops.size(); ++f) EXPECT_LT(maxDifference(after[f].xyzMm, before[f].xyzMm), 1e-4);
}

// Runs on the GPU machine: batches in flight on three lanes (three streams, each with its graphs and memory
// pool), four of them started before the first is finished (so that the fourth reuses the first's lane with
// another shape) and finished in reverse order, must give each batch's own estimates: those of a pipeline
// that runs one batch at a time. Eagerly and with graphs.
TEST(Pipeline, CudaBatchesInFlightAgreeWithOneAtATime) {
  if (fastestDevice() != Device::Cuda) GTEST_SKIP() << "no CUDA in this build or machine";
  const auto bundle = randomHandView21Bundle(13);
  std::vector<CameraIntrinsics> cameras;
  const std::vector<HandCrop> crops = syntheticCrops(7, cameras);
  ASSERT_GE(crops.size(), 7u);
  struct Job {
    size_t from, count;
    Selector selector;
    int views;
  };
  const std::vector<Job> jobs = {{0, 2, Selector::Uniform, 25},
                                 {2, 2, Selector::Teacher, 3},
                                 {4, 2, Selector::Student, 3},
                                 {6, 1, Selector::Uniform, 25}};
  for (bool graphs : {false, true}) {
    PipelineOptions threeLanes = onCuda(Precision::Float16, true, graphs, true);
    threeLanes.batchesInFlight = 3;
    const Pipeline one(bundle, onCuda(Precision::Float16, true, graphs, true)), three(bundle, threeLanes);
    std::vector<std::vector<Estimate>> reference;
    std::vector<BatchInFlight> started;
    const auto part = [&](const auto& all, const Job& j) {
      return std::vector(all.begin() + static_cast<std::ptrdiff_t>(j.from),
                         all.begin() + static_cast<std::ptrdiff_t>(j.from + j.count));
    };
    for (int round = 0; round < 2; ++round) {  // with graphs: the first round captures, the second replays
      reference.clear();
      started.clear();
      for (const Job& j : jobs) {
        SelectionOptions options;
        options.selector = j.selector;
        options.views = j.views;
        reference.push_back(one.estimateBatch(part(crops, j), part(cameras, j), options));
        started.push_back(three.startBatch(part(crops, j), part(cameras, j), options));
      }
      double worst = 0;
      for (size_t k = jobs.size(); k-- > 0;) {
        const std::vector<Estimate> got = three.finishBatch(started[k]);
        ASSERT_EQ(got.size(), jobs[k].count);
        for (size_t f = 0; f < got.size(); ++f) {
          EXPECT_EQ(got[f].views, reference[k][f].views) << "batch " << k << " frame " << f;
          worst = std::max(worst, maxDifference(got[f].xyzMm, reference[k][f].xyzMm));
        }
      }
      std::cout << "3 batches in flight vs one at a time, graphs " << (graphs ? "on" : "off") << ", round " << round
                << ": " << worst << " mm\n";
      EXPECT_LT(worst, 1e-3);
    }
  }
}

}  // namespace hv
