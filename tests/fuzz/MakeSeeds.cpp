// Writes the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/) with our own writers, so that the
// seeds are what HandView itself produces. Usage: hv_fuzz_make_seeds OUTDIR [ANALYSIS.h5...]; each .h5
// (written by `handview analyze --out x.h5`) is copied with its datasets unchunked, since the writer's
// 256-frame chunks make even a two-frame file megabytes of padding, useless to mutate.
#include "SafetensorsFile.h"
#include "hv/core/CameraIntrinsics.h"
#include "hv/core/DepthFrame.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/io/AnnotationSet.h"
#include "hv/io/DepthImageFile.h"

#include <hdf5.h>
#include <matio.h>
#include <torch/torch.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace {

std::string out;

std::string seed(const std::string& target, const std::string& name) {
  const std::string dir = hv::FileSystem::join(out, target);
  hv::FileSystem::makeDirectories(dir);
  return hv::FileSystem::join(dir, name);
}

void text(const std::string& target, const std::string& name, const std::string& content) {
  std::ofstream(seed(target, name), std::ios::binary) << content;
}

void safetensors() {
  torch::manual_seed(1);
  const std::vector<std::pair<std::string, at::Tensor>> tensors = {
      {"conv.weight", torch::randn({2, 1, 3, 3})}, {"conv.bias", torch::randn({2})}, {"scalar", torch::randn({})}};
  hv::SafetensorsFile::write(seed("safetensors", "f32.safetensors"), tensors, {{"producer", "HandView"}});
  hv::SafetensorsFile::write(seed("safetensors", "f16.safetensors"), tensors, {}, at::kHalf);
  hv::SafetensorsFile::write(seed("safetensors", "bf16.safetensors"), tensors, {}, at::kBFloat16);
  hv::SafetensorsFile::write(seed("safetensors", "i64.safetensors"),
                             {{"steps", torch::arange(4, torch::kLong)}, {"empty", torch::zeros({0, 3})}});
}

// NYU's joint_xyz: kinects x frames x 36 x 3, as MATLAB writes it (v5, compressed v5 and v7.3 = HDF5).
void nyu() {
  const size_t kinects = 1, frames = 1;
  std::vector<double> xyz(kinects * frames * 36 * 3);
  for (size_t i = 0; i < xyz.size(); ++i) xyz[i] = 100.0 + static_cast<double>(i);
  std::vector<float> single(xyz.begin(), xyz.end());
  struct Variant {
    const char* name;
    mat_ft version;
    matio_compression compression;
    bool asSingle;
  };
  for (const Variant& v : {Variant{"v5.mat", MAT_FT_MAT5, MAT_COMPRESSION_NONE, false},
                           Variant{"v5_single.mat", MAT_FT_MAT5, MAT_COMPRESSION_NONE, true},
                           Variant{"v5_zlib.mat", MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, false},
                           Variant{"v73.mat", MAT_FT_MAT73, MAT_COMPRESSION_NONE, false}}) {
    mat_t* mat = Mat_CreateVer(seed("nyu", v.name).c_str(), nullptr, v.version);
    if (!mat) throw hv::Error(std::string("matio cannot write ") + v.name);
    size_t dims[4] = {kinects, frames, 36, 3};
    matvar_t* var = v.asSingle ? Mat_VarCreate("joint_xyz", MAT_C_SINGLE, MAT_T_SINGLE, 4, dims, single.data(), 0)
                               : Mat_VarCreate("joint_xyz", MAT_C_DOUBLE, MAT_T_DOUBLE, 4, dims, xyz.data(), 0);
    Mat_VarWrite(mat, var, v.compression);
    Mat_VarFree(var);
    Mat_Close(mat);
  }
}

void msra() {
  const std::int32_t header[6] = {320, 240, 100, 80, 104, 83};
  std::ofstream bin(seed("msra", "000000_depth.bin"), std::ios::binary);
  bin.write(reinterpret_cast<const char*>(header), sizeof header);
  for (int i = 0; i < 4 * 3; ++i) {
    const float d = 350.0f + static_cast<float>(i);
    bin.write(reinterpret_cast<const char*>(&d), sizeof d);
  }
}

void labels() {
  std::string line = "image_D00000001.png";
  for (int j = 0; j < 21; ++j)
    line += " " + std::to_string(j) + ".5 " + std::to_string(-j) + " " + std::to_string(400 + j);
  text("hands2019", "training_joint_annotation.txt", line + "\n" + line + "\n");
  std::string icvl = "test_seq_1/image_0000.png";
  for (int j = 0; j < 16; ++j) icvl += " " + std::to_string(150 + j) + ".25 " + std::to_string(120 - j) + " 350.5";
  text("labels", "test_seq_1.txt", icvl + "\n" + icvl + "\n");
}

void depthPng() {
  for (const auto& [name, width, height] :
       {std::tuple<const char*, int, int>{"generic_16x12.png", 16, 12}, {"icvl_320x240.png", 320, 240}}) {
    hv::DepthFrame f;
    f.intrinsics = hv::DepthImageFile::cameraForSize(width, height);
    f.depthMm.assign(static_cast<size_t>(width) * height, 0.0f);
    for (int v = height / 4; v < height / 2; ++v)
      for (int u = width / 4; u < width / 2; ++u) f.depthMm[static_cast<size_t>(v) * width + u] = 400.0f + u + v;
    hv::DepthImageFile::write(seed("depthpng", name), f);
  }
  cv::Mat packed(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));  // NYU's (G << 8) | B
  packed(cv::Rect(300, 200, 8, 8)).setTo(cv::Scalar(700 & 0xff, 700 >> 8, 77));
  cv::imwrite(seed("depthpng", "nyu_packed_640x480.png"), packed);
}

void annotations() {
  hv::AnnotationSet set;
  set.recording = "demo";
  set.frameCount = 10;
  set.jointLayout = hv::JointLayout::handView21().name;
  hv::FrameAnnotation a;
  a.tags = {set.tagList.front()};
  a.note = "thumb hidden";
  a.flagged = true;
  set.setFrame(2, a);
  hv::FrameAnnotation corrected;
  corrected.jointsXyzMm = Eigen::MatrixX3d::Constant(21, 3, 12.5);
  corrected.visible.assign(21, true);
  corrected.visible[3] = false;
  corrected.jointsFrom = "fused";
  set.setFrame(7, corrected);
  text("annotations", "demo.annotations.json", set.toJson());
}

// ---- an analysis file copied with unchunked datasets

void check(bool ok, const std::string& what) {
  if (!ok) throw hv::Error("HDF5: " + what);
}

herr_t copyAttribute(hid_t from, const char* name, const H5A_info_t*, void* toPointer) {
  const hid_t to = *static_cast<hid_t*>(toPointer);
  const hid_t attr = H5Aopen(from, name, H5P_DEFAULT), type = H5Aget_type(attr), space = H5Aget_space(attr);
  std::vector<char> buffer(H5Tget_size(type) * static_cast<size_t>(H5Sget_simple_extent_npoints(space)) + 1);
  check(H5Aread(attr, type, buffer.data()) >= 0, std::string("read attribute ") + name);
  const hid_t copy = H5Acreate2(to, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(copy, type, buffer.data()) >= 0, std::string("write attribute ") + name);
  if (H5Tis_variable_str(type) > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, buffer.data());
  H5Aclose(copy), H5Sclose(space), H5Tclose(type), H5Aclose(attr);
  return 0;
}

herr_t copyDataset(hid_t from, const char* name, const H5L_info_t*, void* toPointer) {
  const hid_t to = *static_cast<hid_t*>(toPointer);
  const hid_t ds = H5Dopen2(from, name, H5P_DEFAULT), type = H5Dget_type(ds), space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  const hid_t fixed = H5Screate_simple(rank, dims.data(), nullptr);
  const size_t n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  std::vector<char> buffer(H5Tget_size(type) * n + 1);
  if (n > 0) check(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) >= 0, std::string("read ") + name);
  const hid_t copy = H5Dcreate2(to, name, type, fixed, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n > 0)
    check(H5Dwrite(copy, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) >= 0, std::string("write ") + name);
  if (n > 0 && H5Tis_variable_str(type) > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, buffer.data());
  H5Dclose(copy), H5Sclose(fixed), H5Sclose(space), H5Tclose(type), H5Dclose(ds);
  return 0;
}

void analysis(const std::string& from) {
  const hid_t in = H5Fopen(from.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  check(in >= 0, "open " + from);
  const std::string to = seed("analysis", hv::FileSystem::stem(from) + ".h5");
  // The oldest file format that holds everything: smaller headers than the library's latest.
  hid_t out = H5Fcreate(to.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  check(out >= 0, "create " + to);
  hsize_t at = 0;
  check(H5Aiterate2(in, H5_INDEX_NAME, H5_ITER_INC, &at, copyAttribute, &out) >= 0, "attributes of " + from);
  check(H5Literate(in, H5_INDEX_NAME, H5_ITER_INC, nullptr, copyDataset, &out) >= 0, "datasets of " + from);
  H5Fclose(out);
  H5Fclose(in);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: hv_fuzz_make_seeds OUTDIR [ANALYSIS.h5...]\n";
    return 2;
  }
  try {
    out = argv[1];
    safetensors();
    nyu();
    msra();
    labels();
    depthPng();
    annotations();
    for (int i = 2; i < argc; ++i) analysis(argv[i]);
  } catch (const std::exception& e) {
    std::cerr << "hv_fuzz_make_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
