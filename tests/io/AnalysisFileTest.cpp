// The HDF5 analysis file: what is written is read back, its strings are fixed-length (so that reading a
// file never goes through HDF5's global heap, where every crash fuzzing found in HDF5 lay), a file of
// version 2 with a variable-length string is refused naming it, and version 1 files are still read.
#include "../core/TestData.h"
#include "hv/core/Error.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/io/AnalysisFile.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace hv;

namespace {

constexpr int kJoints = 21;

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hv_analysis_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

AnalysisFileHeader header() {
  AnalysisFileHeader h;
  h.recording = "synth:7:3";
  h.model = "models/handview-synth-r18";
  h.jointLayout = "handview21";
  h.camera = {588.03, 587.07, 320.0, 240.0, 640, 480};
  h.options = Json{{"selector", "teacher"}, {"views", 3}, {"fusion", "confidence"}, {"locator", "gt"}};
  h.recordingFrames = 3;
  h.joints = kJoints;
  return h;
}

// A frame with a full analysis of made-up numbers: the file stores numbers, whatever they mean.
AnalysedFrame frame(int index, const std::string& name) {
  AnalysedFrame f;
  f.frame = index;
  f.name = name;
  FrameAnalysis& a = f.analysis;
  a.crop.centreUvd = {300.0 + index, 220.0, 512.5};
  a.crop.centreXyzMm = {-17.0, -20.25, 512.5};
  a.crop.cubeMm = {280, 280, 280};
  a.crop.cropTrans = Eigen::Matrix3f::Identity() * (1.0f + index);
  a.crop.validPixels = 4000 + index;
  for (int v = 0; v < VirtualCameraRig::kGridViews; ++v) {
    a.teacherLogits.push_back(0.1 * v - index);
    a.studentLogits.push_back(-0.05 * v);
    ViewJoints j;
    j.xyzMm = Eigen::MatrixX3d::Constant(kJoints, 3, 500.0 + v + 100.0 * index);
    a.views.push_back(j);
  }
  f.truthXyzMm = Eigen::MatrixX3d::Constant(kJoints, 3, 505.0 + 100.0 * index);
  return f;
}

// Every string-typed attribute and dataset of the file, with whether it is variable-length.
std::vector<std::pair<std::string, bool>> stringTypes(const std::string& path) {
  std::vector<std::pair<std::string, bool>> out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0);
  hsize_t at = 0;
  H5Aiterate2(
      file, H5_INDEX_NAME, H5_ITER_INC, &at,
      [](hid_t object, const char* name, const H5A_info_t*, void* list) -> herr_t {
        const hid_t attr = H5Aopen(object, name, H5P_DEFAULT), type = H5Aget_type(attr);
        if (H5Tget_class(type) == H5T_STRING)
          static_cast<std::vector<std::pair<std::string, bool>>*>(list)->emplace_back(name,
                                                                                      H5Tis_variable_str(type) > 0);
        H5Tclose(type), H5Aclose(attr);
        return 0;
      },
      &out);
  for (const char* dataset : {"name", "error"}) {
    const hid_t ds = H5Dopen2(file, dataset, H5P_DEFAULT);
    const hid_t type = H5Dget_type(ds);
    EXPECT_EQ(H5Tget_class(type), H5T_STRING) << dataset;
    out.emplace_back(dataset, H5Tis_variable_str(type) > 0);
    H5Tclose(type), H5Dclose(ds);
  }
  H5Fclose(file);
  return out;
}

std::string errorOf(const std::string& path) {
  try {
    AnalysisFileReader reader(path);
    reader.readAll();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AnalysisFile, readsBackWhatItWrote) {
  const std::string path = scratch("round.h5");
  const std::string longError = "no valid hand in the cube: " + std::string(3000, 'x');
  {
    AnalysisFileWriter writer(path, header());
    writer.append(frame(0, "Tiefe_ü_0000.png"));
    writer.append(AnalysedFrame::failed(1, "手_0001.png", longError));
    writer.append(frame(2, ""));
    writer.commit();
  }
  const AnalysisFileReader reader(path);
  EXPECT_EQ(reader.header().recording, "synth:7:3");
  EXPECT_EQ(reader.header().model, "models/handview-synth-r18");
  EXPECT_EQ(reader.header().options.at("locator"), "gt");
  EXPECT_EQ(reader.header().shard, "");
  ASSERT_EQ(reader.size(), 3);
  const std::vector<AnalysedFrame> frames = reader.readAll();
  EXPECT_EQ(frames[0].name, "Tiefe_ü_0000.png");
  EXPECT_TRUE(frames[0].ok());
  EXPECT_EQ(frames[1].name, "手_0001.png");
  EXPECT_EQ(frames[1].error, longError);
  EXPECT_EQ(frames[2].name, "");
  EXPECT_TRUE(frames[2].ok());
  EXPECT_EQ(frames[2].analysis.crop.validPixels, 4002);
  EXPECT_EQ(frames[2].analysis.views[24].xyzMm(20, 2), 724.0);
  EXPECT_EQ(frames[2].analysis.teacherLogits[3], 0.3 - 2);
  EXPECT_EQ(reader.readErrors(0, 3), (std::vector<std::string>{"", longError, ""}));
  // A window of frames reads only those frames' strings.
  EXPECT_EQ(reader.read(1, 2)[1].name, "");
  EXPECT_EQ(reader.read(1).error, longError);
}

TEST(AnalysisFile, writesEveryStringFixedLength) {
  const std::string path = scratch("fixed.h5");
  {
    AnalysisFileWriter writer(path, header());
    writer.append(frame(0, "a.png"));
    writer.append(AnalysedFrame::failed(1, "b.png", "no valid hand"));
    writer.commit();
  }
  const auto types = stringTypes(path);
  EXPECT_GE(types.size(), 11u);  // format, recording, model, joint_layout, options, ... and name, error
  for (const auto& [name, variable] : types) EXPECT_FALSE(variable) << name;
}

TEST(AnalysisFile, writesAnEmptyFile) {
  const std::string path = scratch("empty.h5");
  {
    AnalysisFileWriter writer(path, header());
    writer.commit();
  }
  const AnalysisFileReader reader(path);
  EXPECT_EQ(reader.size(), 0);
  EXPECT_TRUE(reader.readAll().empty());
}

TEST(AnalysisFile, refusesAVariableLengthStringInVersion2) {
  for (const bool inDataset : {false, true}) {
    const std::string path = scratch(inDataset ? "vlen-dataset.h5" : "vlen-attribute.h5");
    {
      AnalysisFileWriter writer(path, header());
      writer.append(frame(0, "a.png"));
      writer.commit();
    }
    // Replaces the model attribute (or the name dataset) by a variable-length string of the same text.
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const char* text = inDataset ? "a.png" : "models/handview-synth-r18";
    if (inDataset) {
      ASSERT_GE(H5Ldelete(file, "name", H5P_DEFAULT), 0);
      const hsize_t one = 1;
      const hid_t space = H5Screate_simple(1, &one, nullptr);
      const hid_t ds = H5Dcreate2(file, "name", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      ASSERT_GE(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), 0);
      H5Dclose(ds), H5Sclose(space);
    } else {
      ASSERT_GE(H5Adelete(file, "model"), 0);
      const hid_t space = H5Screate(H5S_SCALAR);
      const hid_t attr = H5Acreate2(file, "model", type, space, H5P_DEFAULT, H5P_DEFAULT);
      ASSERT_GE(H5Awrite(attr, type, &text), 0);
      H5Aclose(attr), H5Sclose(space);
    }
    H5Tclose(type), H5Fclose(file);
    const std::string message = errorOf(path);
    EXPECT_EQ(message.rfind(path + ": damaged analysis file (", 0), 0u) << message;
    EXPECT_NE(message.find(inDataset ? "dataset name" : "attribute 'model'"), std::string::npos) << message;
    EXPECT_NE(message.find("variable-length"), std::string::npos) << message;
  }
}

TEST(AnalysisFile, refusesAnUnknownVersion) {
  const std::string path = scratch("version3.h5");
  {
    AnalysisFileWriter writer(path, header());
    writer.commit();
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t attr = H5Aopen(file, "version", H5P_DEFAULT);
  const double three = 3;
  H5Awrite(attr, H5T_NATIVE_DOUBLE, &three);
  H5Aclose(attr), H5Fclose(file);
  EXPECT_EQ(errorOf(path), path + ": unsupported analysis file version 3");
}

TEST(AnalysisFile, readsVersion1) {
  const std::string path = test::dataPath("analysis/version1.h5");
  const AnalysisFileReader reader(path);
  for (const auto& [name, variable] : stringTypes(path)) EXPECT_TRUE(variable) << name;  // the legacy path
  EXPECT_EQ(reader.header().jointLayout, "handview21");
  ASSERT_GT(reader.size(), 0);
  const std::vector<AnalysedFrame> frames = reader.readAll();
  EXPECT_FALSE(frames.front().name.empty());
  EXPECT_EQ(frames.front().analysis.views.size(), 25u);
}

// Found by fuzzing (`hv_fuzz_analysis`, 2026-12-18): an object header whose claimed size makes HDF5's
// metadata cache ask for about 17 EB while the file is opened. The allocation fails, HDF5 fails the open,
// and the file is refused naming it.
TEST(AnalysisFile, refusesAFileWhoseHeaderClaimsExabytes) {
  const std::string path = test::dataPath("analysis/claims-exabytes.h5");
  EXPECT_EQ(errorOf(path), path + ": damaged HDF5 file (HDF5 cannot open it)");
}

// Found by fuzzing (`hv_fuzz_analysis`, 2026-12-18): a frame index whose extent claims 2^46 + 2 frames made
// the reader allocate a petabyte for it. A file holds every frame's numbers, so the claim is checked
// against the file's size first.
TEST(AnalysisFile, refusesAFrameIndexLongerThanTheFileCouldHold) {
  const std::string path = test::dataPath("analysis/claims-2e46-frames.h5");
  const std::string message = errorOf(path);
  EXPECT_EQ(message.rfind(path + ": damaged analysis file (its frame index claims 70368744177666 frames", 0), 0u)
      << message;
}

// Found by fuzzing (`hv_fuzz_analysis`, UBSan, 2026-12-18): a camera height of -7e50, which the reader
// turned into an int before checking it (undefined behaviour). Whole-number attributes are now checked as
// numbers first.
TEST(AnalysisFile, refusesAWholeNumberAttributeOutOfRange) {
  const std::string path = test::dataPath("analysis/camera-height-out-of-range.h5");
  EXPECT_EQ(errorOf(path), path + ": damaged analysis file (camera height)");
}

// Found by fuzzing (`hv_fuzz_analysis`, a 20 s timeout, 2026-12-18): a dataset whose stored type was
// changed, so that HDF5 converted it on reading and allocated and cleared gigabytes for that. A dataset
// of another type than the writer's is refused unread.
TEST(AnalysisFile, refusesADatasetOfAnotherType) {
  const std::string path = test::dataPath("analysis/another-type.h5");
  EXPECT_EQ(errorOf(path),
            path + ": damaged analysis file (dataset uniform_teacher_logits is not of the type HandView writes)");
}

// A chunk larger than the writer ever makes, which HDF5 would allocate whole to read any frame of it.
TEST(AnalysisFile, refusesChunksLargerThanEverWritten) {
  const std::string path = scratch("huge-chunks.h5");
  {
    AnalysisFileWriter writer(path, header());
    writer.append(frame(0, "a.png"));
    writer.commit();
  }
  // error_mm again, chunked by 2^26 frames of 8 bytes: 512 MiB a chunk.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(file, "error_mm", H5P_DEFAULT), 0);
  const hsize_t one = 1, unlimited = H5S_UNLIMITED, chunk = hsize_t(1) << 26;
  const hid_t space = H5Screate_simple(1, &one, &unlimited), plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 1, &chunk);
  const hid_t ds = H5Dcreate2(file, "error_mm", H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  H5Dclose(ds), H5Pclose(plist), H5Sclose(space), H5Fclose(file);
  const std::string message = errorOf(path);
  EXPECT_EQ(message.rfind(path + ": damaged analysis file (dataset error_mm claims chunks of ", 0), 0u) << message;
}
