// The HDF5 analysis file: one dataset per quantity, frames along the first axis, chunked by frame.
#include "hv/io/AnalysisFile.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/VirtualCameraRig.h"

#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace hv {
namespace {

constexpr const char* kFormat = "handview-analysis";
// Version 2 stores every string fixed-length. Version 1's variable-length strings live in HDF5's global
// heap, and every crash that fuzzing found in HDF5 1.10 went through reading that heap (H5HG_read); a
// version-2 file is refused if any of its strings is variable-length, so its reads never go there.
// Version 1 files, written before 2026-12-18, are still read.
constexpr int kVersion = 2;
constexpr int kLegacyVersion = 1;
// Far above any name, message or options object we write; it bounds what a crafted type makes us allocate.
constexpr size_t kMaxStringBytes = 1 << 20;
// HDF5 allocates a whole chunk, of the size the file claims, to read any part of it: larger chunks than
// we ever write (256 frames of the largest layout; strings at most half this) are refused unread.
constexpr hsize_t kMaxChunkBytes = hsize_t(256) << 20;

constexpr hsize_t kChunkFrames = 256;
constexpr int kViews = VirtualCameraRig::kGridViews;
const int kUniformSizes[] = {1, 3, 9, 15, 25};
constexpr int kUniformLogits = 1 + 3 + 9 + 15 + 25;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Library code never prints: HDF5's own error stack printing is switched off once.
void quietHdf5() {
  // The thread-safe library keeps an error stack per thread: each thread that uses it is quietened.
  thread_local const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

// An HDF5 handle closed when it goes.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  ~Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  // Gives the id up without closing it (for a caller that closes it itself and checks how that went).
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// A chunked dataset's claimed chunk must be one we could have written.
void checkChunk(hid_t dataset, const std::string& path, const char* name) {
  Handle plist(H5Dget_create_plist(dataset), H5Pclose);
  if (!plist.ok() || H5Pget_layout(plist.get()) != H5D_CHUNKED) return;
  hsize_t dims[H5S_MAX_RANK];
  const int rank = H5Pget_chunk(plist.get(), H5S_MAX_RANK, dims);
  Handle type(H5Dget_type(dataset), H5Tclose);
  long double bytes = type.ok() ? H5Tget_size(type.get()) : 0;
  for (int k = 0; k < rank; ++k) bytes *= dims[k];
  if (rank <= 0 || bytes <= 0 || bytes > kMaxChunkBytes)
    throw Error(path + ": damaged analysis file (dataset " + name + " claims chunks of " +
                std::to_string(static_cast<double>(bytes)) + " bytes)");
}

// A UTF-8 string type: fixed-length of `bytes` (null-padded), or variable-length (version 1) for 0.
Handle stringType(size_t bytes) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), bytes == 0 ? H5T_VARIABLE : bytes);
  if (bytes != 0) H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

// The width of a fixed-length string type in a file, or 0 for a variable-length one; a type that is no
// string, or wider than we ever write, is damage.
size_t storedStringBytes(hid_t type, const std::string& path, const std::string& what) {
  if (type < 0 || H5Tget_class(type) != H5T_STRING)
    throw Error(path + ": damaged analysis file (" + what + " is not a string)");
  if (H5Tis_variable_str(type) > 0) return 0;
  const size_t bytes = H5Tget_size(type);
  if (bytes == 0 || bytes > kMaxStringBytes)
    throw Error(path + ": damaged analysis file (" + what + " claims strings of " + std::to_string(bytes) + " bytes)");
  return bytes;
}

// A null-padded fixed-length string as text: up to its first NUL.
std::string fromFixed(const char* bytes, size_t width) {
  return std::string(bytes, std::find(bytes, bytes + width, '\0'));
}

void check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) throw Error(path + ": HDF5 could not " + what);
}

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value, const std::string& path) {
  Handle type = stringType(std::max<size_t>(value.size(), 1));
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) throw Error(path + ": HDF5 could not create attribute " + name);
  std::string padded = value;
  padded.resize(std::max<size_t>(value.size(), 1), '\0');
  check(H5Awrite(attr.get(), type.get(), padded.data()), path, "write attribute " + name);
}

void writeNumberAttribute(hid_t object, const std::string& name, const std::vector<double>& values,
                          const std::string& path) {
  const hsize_t n = values.size();
  Handle space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle attr(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) throw Error(path + ": HDF5 could not create attribute " + name);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values.data()), path, "write attribute " + name);
}

// `legacy`: the file is of version 1, whose strings are variable-length.
std::string readStringAttribute(hid_t object, const std::string& name, const std::string& path, bool legacy,
                                bool required = true) {
  if (H5Aexists(object, name.c_str()) <= 0) {
    if (required) throw Error(path + ": not a HandView analysis file (no '" + name + "' attribute)");
    return {};
  }
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle stored(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const std::string what = "attribute '" + name + "'";
  const size_t bytes = storedStringBytes(stored.get(), path, what);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) throw Error(path + ": damaged analysis file (" + what + ")");
  if (bytes == 0 && !legacy)
    throw Error(path + ": damaged analysis file (" + what + " is a variable-length string, which version " +
                std::to_string(kVersion) + " never writes)");
  if (bytes == 0) {
    Handle type = stringType(0);
    char* text = nullptr;
    check(H5Aread(attr.get(), type.get(), &text), path, "read attribute " + name);
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  std::vector<char> text(bytes);
  Handle type = stringType(bytes);
  check(H5Aread(attr.get(), type.get(), text.data()), path, "read attribute " + name);
  return fromFixed(text.data(), bytes);
}

std::vector<double> readNumberAttribute(hid_t object, const std::string& name, const std::string& path) {
  if (H5Aexists(object, name.c_str()) <= 0) throw Error(path + ": damaged analysis file (no '" + name + "' attribute)");
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n <= 0 || n > 64) throw Error(path + ": damaged analysis file (attribute '" + name + "')");
  std::vector<double> out(static_cast<size_t>(n));
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, out.data()), path, "read attribute " + name);
  return out;
}

// An attribute's number that must be a whole number in [low, high]: checked before it becomes an int.
int wholeNumber(double value, double low, double high, const std::string& path, const std::string& what) {
  if (!std::isfinite(value) || value != std::floor(value) || value < low || value > high)
    throw Error(path + ": damaged analysis file (" + what + ")");
  return static_cast<int>(value);
}

// One quantity: frames along the first axis, `tail` the shape of one frame's value.
struct Column {
  const char* name;
  hid_t fileType, memType;
  std::vector<hsize_t> tail;
  hsize_t perFrame() const {
    hsize_t n = 1;
    for (hsize_t d : tail) n *= d;
    return n;
  }
};

std::vector<Column> columns(int joints, int selected) {
  const hsize_t j = static_cast<hsize_t>(joints), v = kViews, n = static_cast<hsize_t>(selected);
  return {
      {"frame", H5T_STD_I32LE, H5T_NATIVE_INT, {}},
      {"name", -1, -1, {}},
      {"error", -1, -1, {}},
      {"centre_uvd", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}},
      {"centre_xyz_mm", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}},
      {"cube_mm", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}},
      {"crop_trans", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {3, 3}},
      {"valid_pixels", H5T_STD_I32LE, H5T_NATIVE_INT, {}},
      {"teacher_logits", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {v}},
      {"student_logits", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {v}},
      {"uniform_teacher_logits", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {kUniformLogits}},
      {"view_xyz_mm", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {v, j, 3}},
      {"truth_xyz_mm", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {j, 3}},
      {"xyz_mm", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {j, 3}},
      {"views", H5T_STD_I32LE, H5T_NATIVE_INT, {n}},
      {"weights", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}},
      {"error_mm", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}},
  };
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

SelectionOptions selectionFrom(const Json& options) {
  SelectionOptions s;
  if (!options.is_object()) return s;
  return readJson("options", [&] {
    if (options.contains("selector")) s.selector = selectorFromName(jsonField<std::string>(options, "selector"));
    if (options.contains("views")) s.views = jsonField<int>(options, "views");
    if (options.contains("fusion")) s.fusion = fusionFromName(jsonField<std::string>(options, "fusion"));
    if (options.contains("random_seed")) s.randomSeed = jsonField<std::uint64_t>(options, "random_seed");
    return s;
  });
}

}  // namespace

SelectionOptions AnalysisFileHeader::selection() const { return selectionFrom(options); }

// ---- writing

struct AnalysisFileWriter::State {
  std::string path, temporary;
  AnalysisFileHeader header;
  SelectionOptions selection;
  std::vector<Column> cols;
  Handle file;
  std::map<std::string, Handle> datasets;
  // The frames not yet written, one buffer per numeric column.
  std::map<std::string, std::vector<char>> buffers;
  // Every frame's name and error, written at commit.
  std::vector<std::string> names, errors;
  hsize_t buffered = 0, written = 0;
  bool committed = false;

  template <typename T>
  void push(const char* column, const T* values, size_t n) {
    std::vector<char>& b = buffers[column];
    const char* bytes = reinterpret_cast<const char*>(values);
    b.insert(b.end(), bytes, bytes + n * sizeof(T));
  }
  void flush();
  void writeStrings(const char* column, const std::vector<std::string>& text);
};

AnalysisFileWriter::AnalysisFileWriter(const std::string& path, AnalysisFileHeader header)
    : state_(std::make_unique<State>()) {
  quietHdf5();
  State& s = *state_;
  s.path = path;
  s.header = std::move(header);
  if (s.header.joints <= 0) throw Error(path + ": an analysis file needs the model's joint count");
  if (s.header.created.empty()) s.header.created = utcNow();
  s.selection = s.header.selection();
  s.selection.validate();
  s.cols = columns(s.header.joints, s.selection.views);
  s.temporary = AtomicFile::temporaryPath(path, ".part.h5");
  s.file = Handle(H5Fcreate(s.temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!s.file.ok()) throw Error(path + ": cannot be written (HDF5 could not create " + s.temporary + ")");
  const hid_t root = s.file.get();
  const AnalysisFileHeader& h = s.header;
  writeStringAttribute(root, "format", kFormat, path);
  writeNumberAttribute(root, "version", {double(kVersion)}, path);
  writeStringAttribute(root, "recording", h.recording, path);
  writeStringAttribute(root, "model", h.model, path);
  writeStringAttribute(root, "joint_layout", h.jointLayout, path);
  writeNumberAttribute(
      root, "camera",
      {h.camera.fx, h.camera.fy, h.camera.u0, h.camera.v0, double(h.camera.width), double(h.camera.height)}, path);
  writeStringAttribute(root, "options", (h.options.is_null() ? Json::object() : h.options).dump(), path);
  writeStringAttribute(root, "shard", h.shard, path);
  writeNumberAttribute(root, "recording_frames", {double(h.recordingFrames)}, path);
  writeNumberAttribute(root, "joints", {double(h.joints)}, path);
  writeStringAttribute(root, "recording_key", h.recordingKey, path);
  writeStringAttribute(root, "model_key", h.modelKey, path);
  writeStringAttribute(root, "created", h.created, path);
  for (const Column& c : s.cols) {
    if (c.fileType < 0) continue;  // the strings are written whole at commit, as wide as the longest
    std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{kChunkFrames};
    for (hsize_t d : c.tail) dims.push_back(d), max.push_back(d), chunk.push_back(d);
    Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), H5Sclose);
    Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data());
    Handle ds(H5Dcreate2(root, c.name, c.fileType, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) throw Error(path + ": HDF5 could not create dataset " + c.name);
    s.datasets.emplace(c.name, std::move(ds));
  }
}

AnalysisFileWriter::~AnalysisFileWriter() {
  if (!state_->committed) {
    state_->datasets.clear();
    state_->file = Handle();
    std::remove(state_->temporary.c_str());
  }
}

int AnalysisFileWriter::written() const { return static_cast<int>(state_->written + state_->buffered); }

void AnalysisFileWriter::append(const AnalysedFrame& f) {
  State& s = *state_;
  const int j = s.header.joints, n = s.selection.views;
  const int frame = f.frame;
  s.push("frame", &frame, 1);
  s.names.push_back(f.name);
  s.errors.push_back(f.error);
  std::vector<double> nan3(3, kNaN);
  const FrameAnalysis& a = f.analysis;
  const bool ok = f.ok();
  if (ok && (a.views.size() != size_t(kViews) || a.teacherLogits.size() != size_t(kViews)))
    throw Error(s.path + ": frame " + std::to_string(frame) + " has no full analysis of 25 views");
  s.push("centre_uvd", ok ? a.crop.centreUvd.data() : nan3.data(), 3);
  s.push("centre_xyz_mm", ok ? a.crop.centreXyzMm.data() : nan3.data(), 3);
  s.push("cube_mm", ok ? a.crop.cubeMm.data() : nan3.data(), 3);
  Eigen::Matrix<float, 3, 3, Eigen::RowMajor> trans = a.crop.cropTrans;
  if (!ok) trans.setConstant(std::numeric_limits<float>::quiet_NaN());
  s.push("crop_trans", trans.data(), 9);
  const int valid = ok ? a.crop.validPixels : 0;
  s.push("valid_pixels", &valid, 1);
  std::vector<double> logits(kViews, kNaN);
  s.push("teacher_logits", ok ? a.teacherLogits.data() : logits.data(), kViews);
  s.push("student_logits", ok && a.studentLogits.size() == size_t(kViews) ? a.studentLogits.data() : logits.data(),
         kViews);
  std::vector<double> uniform;
  for (int size : kUniformSizes) {
    const auto it = a.uniformTeacherLogits.find(size);
    for (int k = 0; k < size; ++k)
      uniform.push_back(ok && it != a.uniformTeacherLogits.end() && it->second.size() == size_t(size) ? it->second[k]
                                                                                                      : kNaN);
  }
  s.push("uniform_teacher_logits", uniform.data(), uniform.size());
  std::vector<double> views(static_cast<size_t>(kViews * j * 3), kNaN);
  for (int v = 0; ok && v < kViews; ++v) {
    const Eigen::MatrixX3d& m = a.views[static_cast<size_t>(v)].xyzMm;
    if (m.rows() != j)
      throw Error(s.path + ": frame " + std::to_string(frame) + " has " + std::to_string(m.rows()) + " joints, not " +
                  std::to_string(j));
    for (int r = 0; r < j; ++r)
      for (int k = 0; k < 3; ++k) views[static_cast<size_t>((v * j + r) * 3 + k)] = m(r, k);
  }
  s.push("view_xyz_mm", views.data(), views.size());
  auto rows = [j](const std::optional<Eigen::MatrixX3d>& m) {
    std::vector<double> out(static_cast<size_t>(j * 3), kNaN);
    if (m && m->rows() == j)
      for (int r = 0; r < j; ++r)
        for (int k = 0; k < 3; ++k) out[static_cast<size_t>(r * 3 + k)] = (*m)(r, k);
    return out;
  };
  s.push("truth_xyz_mm", rows(f.truthXyzMm).data(), static_cast<size_t>(j * 3));
  std::optional<FrameResult> fused;
  if (ok) {
    try {
      fused = f.result(s.selection, false);
    } catch (const Error&) {
    }
  }
  s.push("xyz_mm", rows(fused ? std::optional<Eigen::MatrixX3d>(fused->xyzMm) : std::nullopt).data(),
         static_cast<size_t>(j * 3));
  std::vector<int> selected(static_cast<size_t>(n), -1);
  std::vector<double> weights(static_cast<size_t>(n), kNaN);
  if (fused) {
    std::copy(fused->views.begin(), fused->views.end(), selected.begin());
    std::copy(fused->weights.begin(), fused->weights.end(), weights.begin());
  }
  s.push("views", selected.data(), selected.size());
  s.push("weights", weights.data(), weights.size());
  const double error = fused && fused->errorMm ? *fused->errorMm : kNaN;
  s.push("error_mm", &error, 1);
  if (++s.buffered >= kChunkFrames) s.flush();
}

void AnalysisFileWriter::State::flush() {
  quietHdf5();
  if (buffered == 0) return;
  for (const Column& c : cols) {
    if (c.fileType < 0) continue;
    const hid_t ds = datasets.at(c.name).get();
    std::vector<hsize_t> size{written + buffered}, start{written}, count{buffered};
    for (hsize_t d : c.tail) size.push_back(d), start.push_back(0), count.push_back(d);
    check(H5Dset_extent(ds, size.data()), path, std::string("extend ") + c.name);
    Handle fileSpace(H5Dget_space(ds), H5Sclose);
    H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Handle memSpace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
    check(H5Dwrite(ds, c.memType, memSpace.get(), fileSpace.get(), H5P_DEFAULT, buffers[c.name].data()), path,
          std::string("write ") + c.name);
  }
  written += buffered;
  buffered = 0;
  buffers.clear();
}

void AnalysisFileWriter::State::writeStrings(const char* column, const std::vector<std::string>& text) {
  size_t width = 1;
  for (const std::string& t : text) width = std::max(width, t.size());
  if (width > kMaxStringBytes)
    throw Error(path + ": a frame's " + column + " is longer than " + std::to_string(kMaxStringBytes) + " bytes");
  const hsize_t n = text.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  // Chunked and deflated: the column is as wide as its longest string, mostly padding.
  if (n > 0) {
    const hsize_t chunk = std::clamp<hsize_t>(kMaxChunkBytes / 2 / width, 1, std::min<hsize_t>(n, 4096));
    H5Pset_chunk(properties.get(), 1, &chunk);
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(properties.get(), 1);
  }
  Handle type = stringType(width);
  Handle ds(H5Dcreate2(file.get(), column, type.get(), space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds.ok()) throw Error(path + ": HDF5 could not create dataset " + column);
  if (n == 0) return;
  std::vector<char> bytes(static_cast<size_t>(n) * width, '\0');
  for (size_t k = 0; k < text.size(); ++k) std::copy(text[k].begin(), text[k].end(), bytes.begin() + long(k * width));
  check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), path,
        std::string("write ") + column);
}

void AnalysisFileWriter::commit() {
  quietHdf5();
  State& s = *state_;
  s.flush();
  s.writeStrings("name", s.names);
  s.writeStrings("error", s.errors);
  s.datasets.clear();
  if (H5Fclose(s.file.release()) < 0) AtomicFile::abandon(s.temporary, s.path, "HDF5 could not finish the file");
  AtomicFile::commit(s.temporary, s.path);
  s.committed = true;
}

// ---- reading

struct AnalysisFileReader::State {
  std::string path;
  AnalysisFileHeader header;
  Handle file;
  std::vector<int> frames;
  std::vector<Column> cols;
  int selected = 0;
  bool legacy = false;

  template <typename T>
  std::vector<T> column(const Column& c, hsize_t at, hsize_t n) const {
    quietHdf5();
    std::vector<T> out(static_cast<size_t>(n * c.perFrame()));
    Handle ds(H5Dopen2(file.get(), c.name, H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) throw Error(path + ": damaged analysis file (no dataset " + c.name + ")");
    checkChunk(ds.get(), path, c.name);
    // Exactly the type the writer stores: HDF5 then converts nothing (its type conversion is where
    // damaged files overflow its buffers), and a crafted type cannot size a conversion buffer.
    Handle stored(H5Dget_type(ds.get()), H5Tclose);
    if (!stored.ok() || H5Tequal(stored.get(), c.fileType) <= 0)
      throw Error(path + ": damaged analysis file (dataset " + std::string(c.name) +
                  " is not of the type HandView writes)");
    Handle fileSpace(H5Dget_space(ds.get()), H5Sclose);
    std::vector<hsize_t> dims(static_cast<size_t>(H5Sget_simple_extent_ndims(fileSpace.get())));
    H5Sget_simple_extent_dims(fileSpace.get(), dims.data(), nullptr);
    std::vector<hsize_t> start{at}, count{n};
    for (hsize_t d : c.tail) start.push_back(0), count.push_back(d);
    if (dims.size() != count.size() || dims[0] < at + n || !std::equal(dims.begin() + 1, dims.end(), count.begin() + 1))
      throw Error(path + ": damaged analysis file (dataset " + std::string(c.name) + " has the wrong shape)");
    if (n == 0) return out;
    H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Handle memSpace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
    check(H5Dread(ds.get(), c.memType, memSpace.get(), fileSpace.get(), H5P_DEFAULT, out.data()), path,
          std::string("read ") + c.name + " (the file is damaged)");
    return out;
  }
  std::vector<std::string> strings(const Column& c, hsize_t at, hsize_t n) const {
    quietHdf5();
    Handle ds(H5Dopen2(file.get(), c.name, H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) throw Error(path + ": damaged analysis file (no dataset " + c.name + ")");
    checkChunk(ds.get(), path, c.name);
    std::vector<std::string> out;
    Handle fileSpace(H5Dget_space(ds.get()), H5Sclose);
    hsize_t stored = 0;
    if (H5Sget_simple_extent_ndims(fileSpace.get()) != 1 ||
        (H5Sget_simple_extent_dims(fileSpace.get(), &stored, nullptr), stored < at + n))
      throw Error(path + ": damaged analysis file (dataset " + std::string(c.name) + " has the wrong shape)");
    Handle storedType(H5Dget_type(ds.get()), H5Tclose);
    const size_t width = storedStringBytes(storedType.get(), path, std::string("dataset ") + c.name);
    if (width == 0 && !legacy)
      throw Error(path + ": damaged analysis file (dataset " + std::string(c.name) +
                  " holds variable-length strings, which version " + std::to_string(kVersion) + " never writes)");
    if (n == 0) return out;
    H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, &at, nullptr, &n, nullptr);
    Handle memSpace(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle type = stringType(width);
    if (width == 0) {
      std::vector<char*> text(static_cast<size_t>(n), nullptr);
      check(H5Dread(ds.get(), type.get(), memSpace.get(), fileSpace.get(), H5P_DEFAULT, text.data()), path,
            std::string("read ") + c.name + " (the file is damaged)");
      for (char* t : text) out.emplace_back(t ? t : "");
      H5Dvlen_reclaim(type.get(), memSpace.get(), H5P_DEFAULT, text.data());
      return out;
    }
    std::vector<char> bytes(static_cast<size_t>(n) * width);
    check(H5Dread(ds.get(), type.get(), memSpace.get(), fileSpace.get(), H5P_DEFAULT, bytes.data()), path,
          std::string("read ") + c.name + " (the file is damaged)");
    for (size_t k = 0; k < static_cast<size_t>(n); ++k) out.push_back(fromFixed(bytes.data() + k * width, width));
    return out;
  }
  const Column& col(const char* name) const {
    for (const Column& c : cols)
      if (std::string(c.name) == name) return c;
    throw Error(std::string("no column ") + name);
  }
};

bool AnalysisFileReader::isHdf5(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  return in && std::string(signature, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

AnalysisFileReader::AnalysisFileReader(const std::string& path) : state_(std::make_unique<State>()) {
  quietHdf5();
  State& s = *state_;
  s.path = path;
  if (!FileSystem::isFile(path)) throw Error(path + ": missing or unreadable");
  if (!isHdf5(path)) throw Error(path + ": not an HDF5 file");
  s.file = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!s.file.ok()) throw Error(path + ": damaged HDF5 file (HDF5 cannot open it)");
  const hid_t root = s.file.get();
  if (H5Aexists(root, "format") <= 0) throw Error(path + ": not a HandView analysis file (no 'format' attribute)");
  const double version = readNumberAttribute(root, "version", path).at(0);
  if (version != kVersion && version != kLegacyVersion) {
    std::ostringstream text;
    text << version;
    throw Error(path + ": unsupported analysis file version " + text.str());
  }
  const bool legacy = s.legacy = version == kLegacyVersion;
  if (readStringAttribute(root, "format", path, legacy) != kFormat)
    throw Error(path + ": not a HandView analysis file");
  AnalysisFileHeader& h = s.header;
  h.recording = readStringAttribute(root, "recording", path, legacy);
  h.model = readStringAttribute(root, "model", path, legacy);
  h.jointLayout = readStringAttribute(root, "joint_layout", path, legacy);
  const std::vector<double> cam = readNumberAttribute(root, "camera", path);
  if (cam.size() != 6 || !std::all_of(cam.begin(), cam.end(), [](double v) { return std::isfinite(v); }) ||
      cam[0] <= 0 || cam[1] <= 0)
    throw Error(path + ": damaged analysis file (camera)");
  // The image limits of recording.json's camera.
  h.camera = {cam[0],
              cam[1],
              cam[2],
              cam[3],
              wholeNumber(cam[4], 1, 16384, path, "camera width"),
              wholeNumber(cam[5], 1, 16384, path, "camera height")};
  h.options = parseJson(readStringAttribute(root, "options", path, legacy), path + ": options");
  h.shard = readStringAttribute(root, "shard", path, legacy, false);
  h.recordingFrames = wholeNumber(readNumberAttribute(root, "recording_frames", path).at(0), 0,
                                  std::numeric_limits<int>::max(), path, "recording_frames");
  h.joints = wholeNumber(readNumberAttribute(root, "joints", path).at(0), 1, 1000, path, "joints");
  h.recordingKey = readStringAttribute(root, "recording_key", path, legacy, false);
  h.modelKey = readStringAttribute(root, "model_key", path, legacy, false);
  h.created = readStringAttribute(root, "created", path, legacy, false);
  try {
    s.selected = h.selection().views;
    h.selection().validate();
  } catch (const Error& e) {
    throw Error(path + ": damaged analysis file (options: " + e.what() + ")");
  }
  s.cols = columns(h.joints, s.selected);
  Handle ds(H5Dopen2(root, "frame", H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) throw Error(path + ": damaged analysis file (no frame index)");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  hsize_t n = 0;
  if (H5Sget_simple_extent_ndims(space.get()) != 1) throw Error(path + ": damaged analysis file (frame index)");
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  // Every frame's numbers are stored uncompressed, so a file holds at least that many bytes a frame: a
  // frame index that claims more frames than the file could hold is damage, refused before it is read.
  hsize_t bytesPerFrame = 0;
  for (const Column& c : s.cols)
    if (c.fileType >= 0) bytesPerFrame += c.perFrame() * H5Tget_size(c.fileType);
  const std::uint64_t fileBytes = FileSystem::fileSize(path);
  if (n > hsize_t(std::numeric_limits<int>::max()) || n > fileBytes / bytesPerFrame)
    throw Error(path + ": damaged analysis file (its frame index claims " + std::to_string(n) +
                " frames, more than its " + std::to_string(fileBytes) + " bytes can hold)");
  s.frames = s.column<int>(s.col("frame"), 0, n);
  for (const Column& c : s.cols) {  // shape and type checks only
    if (c.fileType >= 0)
      s.column<char>(Column{c.name, c.fileType, c.memType, c.tail}, 0, 0);
    else
      s.strings(c, n, 0);
  }
}

AnalysisFileReader::~AnalysisFileReader() = default;

const AnalysisFileHeader& AnalysisFileReader::header() const { return state_->header; }
const std::string& AnalysisFileReader::path() const { return state_->path; }
int AnalysisFileReader::size() const { return static_cast<int>(state_->frames.size()); }
int AnalysisFileReader::frameAt(int slot) const { return state_->frames.at(static_cast<size_t>(slot)); }

std::vector<AnalysedFrame> AnalysisFileReader::read(int slot, int count) const {
  const State& s = *state_;
  if (slot < 0 || count < 0 || slot + count > size()) throw Error(s.path + ": frames outside the file asked for");
  const hsize_t at = static_cast<hsize_t>(slot), n = static_cast<hsize_t>(count);
  const int j = s.header.joints;
  const auto names = s.strings(s.col("name"), at, n), errors = s.strings(s.col("error"), at, n);
  const auto centre = s.column<double>(s.col("centre_uvd"), at, n),
             centreXyz = s.column<double>(s.col("centre_xyz_mm"), at, n),
             cube = s.column<double>(s.col("cube_mm"), at, n),
             teacher = s.column<double>(s.col("teacher_logits"), at, n),
             student = s.column<double>(s.col("student_logits"), at, n),
             uniform = s.column<double>(s.col("uniform_teacher_logits"), at, n),
             views = s.column<double>(s.col("view_xyz_mm"), at, n),
             truth = s.column<double>(s.col("truth_xyz_mm"), at, n);
  const auto trans = s.column<float>(s.col("crop_trans"), at, n);
  const auto valid = s.column<int>(s.col("valid_pixels"), at, n);
  std::vector<AnalysedFrame> out;
  out.reserve(static_cast<size_t>(count));
  for (size_t k = 0; k < static_cast<size_t>(count); ++k) {
    const int frame = s.frames[static_cast<size_t>(slot) + k];
    if (!errors[k].empty()) {
      out.push_back(AnalysedFrame::failed(frame, names[k], errors[k]));
      continue;
    }
    AnalysedFrame f;
    f.frame = frame;
    f.name = names[k];
    FrameAnalysis& a = f.analysis;
    a.intrinsics = s.header.camera;
    a.crop.centreUvd = Eigen::Vector3d(centre.data() + 3 * k);
    a.crop.centreXyzMm = Eigen::Vector3d(centreXyz.data() + 3 * k);
    a.crop.cubeMm = Eigen::Vector3d(cube.data() + 3 * k);
    a.crop.cropTrans = Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(trans.data() + 9 * k);
    a.crop.validPixels = valid[k];
    a.teacherLogits.assign(teacher.begin() + static_cast<long>(kViews * k),
                           teacher.begin() + static_cast<long>(kViews * (k + 1)));
    if (!std::isnan(student[kViews * k]))
      a.studentLogits.assign(student.begin() + static_cast<long>(kViews * k),
                             student.begin() + static_cast<long>(kViews * (k + 1)));
    size_t u = kUniformLogits * k;
    for (int size : kUniformSizes) {
      if (!std::isnan(uniform[u]))
        a.uniformTeacherLogits[size].assign(uniform.begin() + static_cast<long>(u),
                                            uniform.begin() + static_cast<long>(u) + size);
      u += static_cast<size_t>(size);
    }
    a.views.resize(kViews);
    for (int v = 0; v < kViews; ++v) {
      Eigen::MatrixX3d& m = a.views[static_cast<size_t>(v)].xyzMm;
      m.resize(j, 3);
      const double* p = views.data() + (k * kViews + static_cast<size_t>(v)) * static_cast<size_t>(j) * 3;
      for (int r = 0; r < j; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = p[r * 3 + c];
    }
    const double* t = truth.data() + k * static_cast<size_t>(j) * 3;
    if (!std::isnan(t[0])) {
      Eigen::MatrixX3d m(j, 3);
      for (int r = 0; r < j; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = t[r * 3 + c];
      f.truthXyzMm = m;
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<double> AnalysisFileReader::readNumbers(const std::string& dataset, int slot, int count) const {
  const State& s = *state_;
  if (slot < 0 || count < 0 || slot + count > size()) throw Error(s.path + ": frames outside the file asked for");
  const Column* column = nullptr;
  for (const Column& c : s.cols)
    if (c.fileType >= 0 && dataset == c.name) column = &c;
  if (!column) throw Error(s.path + ": an analysis file has no numeric dataset " + dataset);
  Column asDouble = *column;
  asDouble.memType = H5T_NATIVE_DOUBLE;
  return s.column<double>(asDouble, static_cast<hsize_t>(slot), static_cast<hsize_t>(count));
}

std::vector<std::string> AnalysisFileReader::readErrors(int slot, int count) const {
  const State& s = *state_;
  if (slot < 0 || count < 0 || slot + count > size()) throw Error(s.path + ": frames outside the file asked for");
  std::vector<std::string> out = s.strings(s.col("error"), static_cast<hsize_t>(slot), static_cast<hsize_t>(count));
  if (out.size() != static_cast<size_t>(count)) throw Error(s.path + ": damaged analysis file (dataset error)");
  return out;
}

FrameResults resultsOf(const AnalysisFileReader& file, bool full) {
  const AnalysisFileHeader& h = file.header();
  FrameResults r;
  r.recording = h.recording;
  r.model = h.model;
  r.jointLayout = h.jointLayout;
  r.camera = h.camera;
  r.options = h.options;
  r.shard = h.shard;
  const SelectionOptions selection = h.selection();
  for (int slot = 0; slot < file.size(); slot += static_cast<int>(kChunkFrames)) {
    for (const AnalysedFrame& f : file.read(slot, std::min<int>(static_cast<int>(kChunkFrames), file.size() - slot))) {
      try {
        r.frames.push_back(f.result(selection, full));
      } catch (const Error& e) {
        r.frames.push_back(AnalysedFrame::failed(f.frame, f.name, e.what()).result(selection, full));
      }
    }
  }
  return r;
}

void mergeAnalysisFiles(const std::vector<std::string>& shards, const std::string& out) {
  if (shards.empty()) throw Error("nothing to merge");
  std::vector<std::unique_ptr<AnalysisFileReader>> files;
  std::vector<FrameResults> headers;  // frames left empty: FrameResults::merge checks the split's rules
  for (const std::string& path : shards) {
    files.push_back(std::make_unique<AnalysisFileReader>(path));
    const AnalysisFileHeader& h = files.back()->header();
    FrameResults r;
    r.recording = h.recording;
    r.model = h.model;
    r.jointLayout = h.jointLayout;
    r.options = h.options;
    r.shard = h.shard;
    headers.push_back(std::move(r));
  }
  FrameResults::merge(headers, shards);
  // Frame order across the shards, each shard read a chunk at a time.
  std::vector<std::tuple<int, size_t, int>> order;  // frame, shard, slot
  for (size_t s = 0; s < files.size(); ++s) {
    for (int slot = 0; slot < files[s]->size(); ++slot) order.emplace_back(files[s]->frameAt(slot), s, slot);
  }
  std::sort(order.begin(), order.end());
  for (size_t k = 1; k < order.size(); ++k) {
    if (std::get<0>(order[k]) == std::get<0>(order[k - 1]))
      throw Error(shards.at(std::get<1>(order[k])) + ": frame " + std::to_string(std::get<0>(order[k])) +
                  " is in two shards");
  }
  AnalysisFileHeader header = files.front()->header();
  header.shard.clear();
  header.created.clear();
  AnalysisFileWriter writer(out, header);
  std::vector<std::pair<int, std::vector<AnalysedFrame>>> buffer(files.size(), {-1, {}});
  for (const auto& [frame, s, slot] : order) {
    auto& [first, frames] = buffer[s];
    if (first < 0 || slot < first || slot >= first + static_cast<int>(frames.size())) {
      first = slot;
      frames = files[s]->read(slot, std::min<int>(static_cast<int>(kChunkFrames), files[s]->size() - slot));
    }
    writer.append(frames[static_cast<size_t>(slot - first)]);
  }
  writer.commit();
}

}  // namespace hv
