// The integer z-buffer renderer against the official views, and its CPU/CUDA/tensor paths against each other.
#include "TestData.h"
#include "ViewBatchRenderer.h"
#include "hv/core/Error.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/ViewRenderer.h"

#include <ATen/ATen.h>
#include <gtest/gtest.h>
#include <random>

using namespace hv;

namespace {

constexpr int kPixels = 176 * 176;

struct GoldenRender {
  CameraIntrinsics intrinsics;
  HandCrop crop;
  std::vector<std::int32_t> views;
};

GoldenRender loadGolden() {
  const std::string dir = test::goldenDir() + "/render/";
  const std::string json = test::readText(dir + "render_golden.json");
  const auto K = test::jsonNumbers(json, "intrinsics", 4);
  const auto com = test::jsonNumbers(json, "com_2d_uvd", 3);
  const auto cube = test::jsonNumbers(json, "cube_mm", 3);
  const auto trans = test::jsonNumbers(json, "crop_trans", 9);
  GoldenRender g;
  g.intrinsics = {K[0], K[1], K[2], K[3], 640, 480};
  g.crop.centreUvd = {com[0], com[1], com[2]};
  g.crop.centreXyzMm = g.intrinsics.uvdToXyz(g.crop.centreUvd);
  g.crop.cubeMm = {cube[0], cube[1], cube[2]};
  for (int i = 0; i < 9; ++i) g.crop.cropTrans(i / 3, i % 3) = static_cast<float>(trans[i]);
  g.crop.depthMm = test::readRaw<float>(dir + "render_input_crop_f32.bin");
  g.views = test::readRaw<std::int32_t>(dir + "render_views_i32.bin");
  return g;
}

std::vector<std::int32_t> renderAll(const HandCrop& crop, const ViewGeometry& geometry) {
  std::vector<ViewRenderParams> params;
  for (int n = 0; n < geometry.viewCount(); ++n) params.push_back(geometry.renderParams(n));
  std::vector<std::int32_t> out(static_cast<size_t>(geometry.viewCount()) * kPixels);
  ViewRenderer::renderCpu(crop.depthMm.data(), 1, params.data(), geometry.viewCount(), out.data());
  return out;
}

double fractionalDistanceToHalf(double x) { return std::abs(x - std::floor(x) - 0.5); }

// Random but realistic crops: blobs of random size, pose and noise, cropped by HandCrop.
std::vector<HandCrop> randomCrops(int count, const CameraIntrinsics& K, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<HandCrop> crops;
  while (static_cast<int>(crops.size()) < count) {
    test::BlobScene scene;
    scene.centreMm = {uniform(rng) * 160 - 80, uniform(rng) * 120 - 60, 350 + uniform(rng) * 450};
    scene.radiiMm = {30 + 40 * uniform(rng), 30 + 40 * uniform(rng), 10 + 30 * uniform(rng)};
    scene.table = uniform(rng) < 0.5;
    DepthFrame frame = test::renderBlobScene(scene, K);
    std::normal_distribution<float> noise(0, 2);
    for (float& d : frame.depthMm) {
      if (d > 0) d = std::round(d + noise(rng));
    }
    crops.push_back(HandCrop::fromFrame(frame, K.xyzToUvd(scene.centreMm), Eigen::Vector3d::Constant(280)));
  }
  return crops;
}

}  // namespace

TEST(ViewRenderer, ReproducesTheOfficialViews) {
  const GoldenRender g = loadGolden();
  ASSERT_EQ(g.crop.depthMm.size(), static_cast<size_t>(kPixels));
  ASSERT_EQ(g.views.size(), static_cast<size_t>(25 * kPixels));
  const ViewGeometry geometry(g.crop, g.intrinsics, VirtualCameraRig::grid25());
  const std::vector<std::int32_t> ours = renderAll(g.crop, geometry);

  // Where do our continuous (unrounded) projections fall? A difference is explained when a source
  // point lands within 2e-3 of a .5 rounding boundary at or next to the differing pixel.
  int differing = 0, explained = 0;
  for (int n = 0; n < 25; ++n) {
    std::vector<char> nearBoundary(kPixels, 0);
    for (int i = 0; i < kPixels; ++i) {
      const float d = std::nearbyint(g.crop.depthMm[i]);
      if (d == 0) continue;
      const Eigen::Vector2d uv = g.crop.cropToOriginal({double(i % 176), double(i / 176)});
      const Eigen::Vector3d xyz = g.intrinsics.uvdToXyz({uv.x(), uv.y(), d});
      const Eigen::Vector3d target = geometry.originalXyzToCrop(n, xyz);
      const double zv = g.crop.depthFromNormalized(0) + target.z() * g.crop.cubeMm.z() / 2;
      const bool boundary = fractionalDistanceToHalf(target.x()) < 2e-3 ||
                            fractionalDistanceToHalf(target.y()) < 2e-3 || fractionalDistanceToHalf(zv) < 2e-3;
      if (!boundary) continue;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int u = int(std::lround(target.x())) + du, v = int(std::lround(target.y())) + dv;
          if (u >= 0 && u < 176 && v >= 0 && v < 176) nearBoundary[v * 176 + u] = 1;
        }
      }
    }
    for (int i = 0; i < kPixels; ++i) {
      if (ours[n * kPixels + i] == g.views[n * kPixels + i]) continue;
      ++differing;
      explained += nearBoundary[i];
    }
  }
  const double identical = 1.0 - double(differing) / (25.0 * kPixels);
  std::cout << "golden render: " << differing << " of " << 25 * kPixels << " pixels differ (" << identical * 100
            << " % identical), " << explained << " of them at .5 rounding boundaries\n";
  EXPECT_GE(identical, 0.999);
  EXPECT_EQ(explained, differing);
}

TEST(ViewRenderer, OriginalViewReproducesTheCropExactly) {
  const GoldenRender g = loadGolden();
  const ViewGeometry geometry(g.crop, g.intrinsics, VirtualCameraRig::grid25());
  const std::vector<std::int32_t> ours = renderAll(g.crop, geometry);
  for (int i = 0; i < kPixels; ++i) {
    ASSERT_EQ(ours[12 * kPixels + i], static_cast<std::int32_t>(std::nearbyint(g.crop.depthMm[i]))) << i;
  }
  for (const HandCrop& crop : randomCrops(3, CameraIntrinsics::preset(Dataset::Nyu), 5)) {
    const ViewGeometry geometryRandom(crop, CameraIntrinsics::preset(Dataset::Nyu), VirtualCameraRig::grid25());
    const ViewRenderParams p = geometryRandom.renderParams(12);
    std::vector<std::int32_t> view(kPixels);
    ViewRenderer::renderCpu(crop.depthMm.data(), 1, &p, 1, view.data());
    for (int i = 0; i < kPixels; ++i) ASSERT_EQ(view[i], static_cast<std::int32_t>(crop.depthMm[i]));
  }
}

TEST(ViewRenderer, PointsBehindTheCameraAreNeverDrawn) {
  const GoldenRender g = loadGolden();
  const ViewGeometry geometry(g.crop, g.intrinsics, VirtualCameraRig::grid25());
  // Turn the camera half around (azimuth 180 degrees) about a centre 200 mm in front of the camera:
  // the hand at about 500 mm lands at z' = 2c - z < 0, behind the virtual camera.
  ViewRenderParams p = geometry.renderParams(12);
  const double rot[9] = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
  std::copy(rot, rot + 9, p.rotation);
  p.centre[0] = p.centre[1] = 0;
  std::vector<std::int32_t> view(kPixels);
  p.centre[2] = 200;
  ViewRenderer::renderCpu(g.crop.depthMm.data(), 1, &p, 1, view.data());
  EXPECT_EQ(std::count(view.begin(), view.end(), 0), kPixels);
  p.centre[2] = g.crop.centreXyzMm.z();  // turning about the hand's own depth keeps it in front: drawn
  ViewRenderer::renderCpu(g.crop.depthMm.data(), 1, &p, 1, view.data());
  EXPECT_GT(kPixels - std::count(view.begin(), view.end(), 0), 1000);
}

TEST(ViewRenderer, TensorBatchEqualsPerFrameRendering) {
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  const std::vector<HandCrop> crops = randomCrops(4, K, 11);
  std::vector<ViewGeometry> geometries;
  at::Tensor batch = at::empty({4, 176, 176}, at::kFloat);
  for (int f = 0; f < 4; ++f) {
    geometries.emplace_back(crops[f], K, VirtualCameraRig::grid25());
    std::memcpy(batch[f].data_ptr<float>(), crops[f].depthMm.data(), kPixels * sizeof(float));
  }
  const std::vector<int> views = {0, 7, 12, 24};
  const at::Tensor out = ViewBatchRenderer::render(batch, ViewBatchRenderer::renderParams(geometries, views));
  ASSERT_EQ(out.sizes(), (at::IntArrayRef{4, 4, 176, 176}));
  for (int f = 0; f < 4; ++f) {
    const std::vector<std::int32_t> single = renderAll(crops[f], geometries[f]);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(std::memcmp(out[f][k].data_ptr<int>(), single.data() + views[k] * kPixels, kPixels * 4), 0);
    }
  }
  EXPECT_THROW(ViewBatchRenderer::render(batch.view({4, 176 * 176}), at::zeros({4, 1, 19}, at::kDouble)), Error);
}

// Runs where this build has the CUDA kernels and LibTorch sees a GPU (the GPU machine).
TEST(ViewRenderer, CudaGivesTheSameIntegersAsTheCpu) {
  if (!ViewRenderer::cudaAvailable() || !at::hasCUDA()) GTEST_SKIP() << "no CUDA renderer or GPU in this build";
  const CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Nyu);
  const GoldenRender g = loadGolden();
  std::vector<HandCrop> crops = randomCrops(63, K, 23);
  crops.push_back(g.crop);
  std::vector<ViewGeometry> geometries;
  at::Tensor batch = at::empty({64, 176, 176}, at::kFloat);
  for (int f = 0; f < 64; ++f) {
    geometries.emplace_back(crops[f], f == 63 ? g.intrinsics : K, VirtualCameraRig::grid25());
    std::memcpy(batch[f].data_ptr<float>(), crops[f].depthMm.data(), kPixels * sizeof(float));
  }
  const at::Tensor params = ViewBatchRenderer::renderParams(geometries, VirtualCameraRig::uniformSubset(25));
  const at::Tensor cpu = ViewBatchRenderer::render(batch, params);
  const at::Tensor gpu = ViewBatchRenderer::render(batch.cuda(), params.cuda()).cpu();
  const long long differing = cpu.ne(gpu).sum().item<int64_t>();
  std::cout << "CUDA vs CPU renderer: " << differing << " differing pixels of " << cpu.numel()
            << " (64 frames x 25 views)\n";
  EXPECT_EQ(differing, 0);
  const long long goldenDiff =
      gpu[63]
          .flatten()
          .ne(at::from_blob(const_cast<std::int32_t*>(g.views.data()), {25 * kPixels}, at::kInt))
          .sum()
          .item<int64_t>();
  std::cout << "CUDA vs official views: " << goldenDiff << " differing pixels\n";
}
