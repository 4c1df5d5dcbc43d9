#include "hv/io/NyuRecording.h"

#include "GroundTruthCheck.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/io/DepthImageFile.h"

#include <matio.h>
#include <zlib.h>
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <memory>

namespace hv {
namespace {

std::vector<std::string> depthFiles(const std::string& folder) {
  std::vector<std::string> files;
  for (const std::string& name : FileSystem::listFiles(folder, ".png")) {
    if (name.rfind("depth_1_", 0) == 0) files.push_back(FileSystem::join(folder, name));
  }
  return files;
}

// NYU has three Kinects and 72 757 training frames; a header claiming far more is damage, refused before
// libmatio allocates it.
constexpr size_t kMaxKinects = 3;
constexpr size_t kMaxFrames = 1u << 19;
constexpr std::uint32_t kMiCompressed = 15;

std::uint32_t fromFile(const unsigned char* bytes, bool bigEndian) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(bytes[bigEndian ? 3 - i : i]) << (8 * i);
  return v;
}

// Inflates `bytes` of a compressed variable to its end, keeping only its first `head.size()` bytes (fewer
// when it is shorter), and returns the inflated size.
std::uint64_t inflatedSize(std::ifstream& in, std::uint64_t bytes, const std::string& who,
                           std::vector<unsigned char>& head) {
  const size_t wanted = head.size();
  head.clear();
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw Error(who + ": zlib could not start");
  std::vector<unsigned char> input(1 << 16), output(1 << 16);
  std::uint64_t total = 0;
  int status = Z_OK;
  while (status != Z_STREAM_END && bytes > 0) {
    const size_t chunk = static_cast<size_t>(std::min<std::uint64_t>(bytes, input.size()));
    if (!in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(chunk))) {
      inflateEnd(&z);
      throw Error(who + " cannot be read");
    }
    bytes -= chunk;
    z.next_in = input.data();
    z.avail_in = static_cast<uInt>(chunk);
    // Until the input is used up and the last call left room in the output: inflate may hold back
    // output (a long match) after it has read the last input byte.
    do {
      z.next_out = output.data();
      z.avail_out = static_cast<uInt>(output.size());
      status = inflate(&z, Z_NO_FLUSH);
      if (status == Z_BUF_ERROR) break;  // no progress without more input
      if (status != Z_OK && status != Z_STREAM_END) {
        const std::string message = z.msg ? z.msg : "zlib error " + std::to_string(status);
        inflateEnd(&z);
        throw Error(who + " is corrupt (" + message + ")");
      }
      const size_t produced = output.size() - z.avail_out;
      if (head.size() < wanted)
        head.insert(head.end(), output.begin(), output.begin() + std::min(produced, wanted - head.size()));
      total += produced;
    } while (status != Z_STREAM_END && (z.avail_in > 0 || z.avail_out == 0));
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END) throw Error(who + " is truncated (its compressed data ends early)");
  return total;
}

// A matrix variable opens with its array flags, dimensions and name, each a sub-element (an 8-byte tag and its
// bytes padded to 8, or a small element of 8 bytes in all). libmatio allocates what the dimensions' and the
// name's byte counts say before it reads them: each must lie inside the variable's `bytes`. `head` holds the
// variable's first bytes after its tag.
void checkMatrixHeader(const std::vector<unsigned char>& head, std::uint64_t bytes, bool bigEndian,
                       const std::string& who) {
  std::uint64_t offset = 0;
  for (const char* part : {"array flags", "dimensions", "name"}) {
    if (offset + 8 > bytes) throw Error(who + " ends inside its " + part);
    if (offset + 8 > head.size()) return;  // beyond what was kept: libmatio reads no sizes past the name
    const std::uint32_t first = fromFile(head.data() + offset, bigEndian);
    const std::uint64_t size = (first >> 16) != 0 ? 8 : 8 + (fromFile(head.data() + offset + 4, bigEndian) + 7) / 8 * 8;
    if (size > bytes - offset) {
      throw Error(who + ": its " + part + " claim " + std::to_string(size - 8) + " bytes, the variable holds " +
                  std::to_string(bytes - offset - 8) + " more");
    }
    offset += size;
  }
}

// MATLAB 5 and 7.3 files open with a 128-byte text header ending in the endian indicator IM (or MI). Anything
// else, a MATLAB 4 file included (it cannot hold joint_xyz's four dimensions), is refused before libmatio
// allocates from sizes it would read in it.
void checkMatHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[128];
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) throw Error(path + ": truncated (no MAT-file header)");
  if (!(header[126] == 'I' && header[127] == 'M') && !(header[126] == 'M' && header[127] == 'I'))
    throw Error(path + ": not a MATLAB 5 or 7.3 MAT-file");
}

// A MAT 5 file (MATLAB 5 to 7.2) is a 128-byte header and top-level variables, each an 8-byte tag (type, byte
// count) and its bytes. libmatio reads a truncated variable, or a compressed one whose data is corrupt,
// without complaint and hands back whatever its buffer held: here every variable must end inside the file
// and every compressed one inflate to its end with a matching checksum. Returns the most bytes one
// variable holds, what bounds the values a variable may claim.
std::uint64_t checkMat5Variables(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t size = FileSystem::fileSize(path);
  unsigned char header[128];
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) throw Error(path + ": truncated (no MAT-file header)");
  const bool bigEndian = header[126] == 'M' && header[127] == 'I';
  if (!bigEndian && !(header[126] == 'I' && header[127] == 'M')) throw Error(path + ": not a MAT-file");
  std::uint64_t position = sizeof header, largest = 0;
  while (position < size) {
    const std::string who = path + ": the variable at byte " + std::to_string(position);
    unsigned char tag[8];
    if (size - position < sizeof tag || !in.read(reinterpret_cast<char*>(tag), sizeof tag)) {
      throw Error(path + ": truncated (" + std::to_string(size - position) + " bytes after the last whole variable)");
    }
    const std::uint32_t type = fromFile(tag, bigEndian);
    const std::uint64_t bytes = fromFile(tag + 4, bigEndian);
    if (bytes > size - position - sizeof tag) {
      throw Error(path + ": truncated (" + who.substr(path.size() + 2) + " needs " + std::to_string(bytes) +
                  " bytes, the file ends " + std::to_string(size - position - sizeof tag) + " bytes later)");
    }
    constexpr std::uint32_t kMiMatrix = 14;
    std::vector<unsigned char> head(64);
    if (type == kMiCompressed) {
      const std::uint64_t inflated = inflatedSize(in, bytes, who, head);
      largest = std::max(largest, inflated);
      // Inflated: the matrix's own tag, then its sub-elements.
      if (head.size() >= 8 && fromFile(head.data(), bigEndian) == kMiMatrix) {
        const std::uint64_t inner = fromFile(head.data() + 4, bigEndian);
        if (inner > inflated - 8)
          throw Error(who + " claims " + std::to_string(inner) + " bytes, " + std::to_string(inflated - 8) +
                      " inflate from it");
        checkMatrixHeader(std::vector<unsigned char>(head.begin() + 8, head.end()), inner, bigEndian, who);
      }
    } else {
      largest = std::max(largest, bytes);
      if (type == kMiMatrix) {
        head.resize(static_cast<size_t>(std::min<std::uint64_t>(bytes, head.size())));
        in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
        checkMatrixHeader(head, bytes, bigEndian, who);
      }
    }
    position += sizeof tag + bytes;
    in.seekg(static_cast<std::streamoff>(position));
  }
  return largest;
}

std::string frameName(const std::vector<std::string>& files, size_t n) {
  return "frame " + std::to_string(n) + " (" + FileSystem::fileName(files[n]) + ")";
}

// joint_xyz as MATLAB stores it: (kinects, frames, 36, 3), column-major; Kinect 1 only.
std::vector<Eigen::MatrixX3d> readJoints(const std::string& path, const std::vector<std::string>& files) {
  const size_t frames = files.size();
  checkMatHeader(path);
  std::unique_ptr<mat_t, decltype(&Mat_Close)> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY), &Mat_Close);
  if (!mat) throw Error(path + ": not a readable MATLAB file");
  const std::uint64_t storedBytes = Mat_GetVersion(mat.get()) == MAT_FT_MAT5 ? checkMat5Variables(path) : 0;
  std::unique_ptr<matvar_t, decltype(&Mat_VarFree)> info(Mat_VarReadInfo(mat.get(), "joint_xyz"), &Mat_VarFree);
  if (!info) throw Error(path + ": has no variable joint_xyz");
  auto dimsText = [&] {
    std::string text;
    for (int i = 0; i < info->rank; ++i) text += (i ? " x " : "") + std::to_string(info->dims[i]);
    return text;
  };
  if (info->rank != 4 || info->dims[2] != 36 || info->dims[3] != 3 || info->dims[0] < 1) {
    throw Error(path + ": joint_xyz is " + dimsText() + ", it must be kinects x frames x 36 x 3");
  }
  if (info->class_type != MAT_C_DOUBLE && info->class_type != MAT_C_SINGLE)
    throw Error(path + ": joint_xyz is not numeric (double or single)");
  const size_t kinects = info->dims[0], count = info->dims[1];
  if (count < frames) {
    throw Error(path + ": joint_xyz holds " + std::to_string(count) + " frames, the folder " + std::to_string(frames) +
                " depth images");
  }
  if (kinects > kMaxKinects || count > kMaxFrames) {
    throw Error(path + ": joint_xyz claims " + dimsText() + " values, more than HandView reads (at most " +
                std::to_string(kMaxKinects) + " Kinects and " + std::to_string(kMaxFrames) + " frames)");
  }
  // MATLAB may store each value in as little as one byte, never in less.
  const std::uint64_t values = static_cast<std::uint64_t>(kinects) * count * 36 * 3;
  if (Mat_GetVersion(mat.get()) == MAT_FT_MAT5 && values > storedBytes) {
    throw Error(path + ": joint_xyz claims " + dimsText() + " values, more than the file holds (truncated?)");
  }
  std::unique_ptr<matvar_t, decltype(&Mat_VarFree)> var(Mat_VarRead(mat.get(), "joint_xyz"), &Mat_VarFree);
  if (!var || !var->data) throw Error(path + ": joint_xyz cannot be read (truncated or corrupt?)");
  const size_t elementBytes = var->class_type == MAT_C_DOUBLE ? sizeof(double) : sizeof(float);
  if (var->class_type != info->class_type || var->nbytes < values * elementBytes) {
    throw Error(path + ": joint_xyz holds fewer values than its dimensions say");
  }
  auto value = [&](size_t n, size_t j, size_t c) {
    const size_t i = 0 + kinects * (n + count * (j + 36 * c));
    return var->class_type == MAT_C_DOUBLE ? static_cast<const double*>(var->data)[i]
                                           : static_cast<double>(static_cast<const float*>(var->data)[i]);
  };
  std::vector<Eigen::MatrixX3d> out;
  const std::vector<int>& keep = JointLayout::nyu36ToNyu14();
  for (size_t n = 0; n < frames; ++n) {
    Eigen::MatrixX3d m(static_cast<Eigen::Index>(keep.size()), 3);
    for (size_t k = 0; k < keep.size(); ++k) {
      for (size_t c = 0; c < 3; ++c) {
        const double v = value(n, static_cast<size_t>(keep[k]), c);
        m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = c == 1 ? -v : v;  // NYU's y is up
      }
    }
    io::checkGroundTruth(m, path + ": joint_xyz of " + frameName(files, n));
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

bool NyuRecording::looksLikeNyu(const std::string& folder) {
  return FileSystem::isFile(FileSystem::join(folder, "joint_data.mat")) && !depthFiles(folder).empty();
}

NyuRecording::NyuRecording(const std::string& folder)
    : name_("NYU " + FileSystem::fileName(folder)), files_(depthFiles(folder)) {
  if (files_.empty()) throw Error(folder + ": holds no NYU depth images (depth_1_*.png)");
  joints_ = readJoints(FileSystem::join(folder, "joint_data.mat"), files_);
}

CameraIntrinsics NyuRecording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Nyu); }
std::string NyuRecording::jointLayout() const { return JointLayout::nyu14().name; }

DepthFrame NyuRecording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  DepthFrame f = DepthImageFile::readPackedRgb(files_[static_cast<size_t>(index)], intrinsics());
  f.groundTruthXyzMm = joints_[static_cast<size_t>(index)];
  f.layoutName = jointLayout();
  return f;
}

}  // namespace hv
