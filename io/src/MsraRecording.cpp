#include "hv/io/MsraRecording.h"

#include "GroundTruthCheck.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace hv {
namespace {
std::vector<std::string> binFiles(const std::string& folder) {
  std::vector<std::string> files;
  for (const std::string& name : FileSystem::listFiles(folder, "_depth.bin"))
    files.push_back(FileSystem::join(folder, name));
  return files;
}
}  // namespace

const std::array<int, 21>& MsraRecording::msraToHandView21() {
  static const std::array<int, 21> map = {0, 17, 18, 19, 20, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  return map;
}

bool MsraRecording::looksLikeMsra(const std::string& folder) {
  return FileSystem::isFile(FileSystem::join(folder, "joint.txt")) && !binFiles(folder).empty();
}

MsraRecording::MsraRecording(const std::string& folder)
    : name_("MSRA " + FileSystem::fileName(folder)), files_(binFiles(folder)) {
  const std::string labels = FileSystem::join(folder, "joint.txt");
  std::ifstream in(labels);
  if (!in) throw Error(labels + ": missing or unreadable");
  std::string line;
  int number = 0;
  auto nextLine = [&] {
    while (std::getline(in, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  long count = -1;
  if (nextLine()) {
    std::istringstream first(line);
    std::string extra;
    if (!(first >> count) || (first >> extra)) count = -1;
  }
  if (count < 0) throw Error(labels + ": line " + std::to_string(number) + ": the first line must be the frame count");
  if (count != static_cast<long>(files_.size())) {
    throw Error(labels + ": lists " + std::to_string(count) + " frames, the folder holds " +
                std::to_string(files_.size()) + " depth files");
  }
  for (long n = 0; n < count; ++n) {
    if (!nextLine()) {
      throw Error(labels + ": truncated: frame " + std::to_string(n) + " of " + std::to_string(count) + " is missing");
    }
    const std::string where = labels + ": line " + std::to_string(number) + " (frame " + std::to_string(n) + ")";
    std::istringstream fields(line);
    std::vector<double> values;
    for (std::string token; fields >> token;) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) throw Error(where + ": '" + token + "' is not a finite number");
      values.push_back(v);
    }
    if (values.size() != 63) {
      throw Error(where + ": " + std::to_string(values.size()) + " values, MSRA has 21 joints x (x y z) = 63");
    }
    Eigen::MatrixX3d xyz(21, 3);
    for (int i = 0; i < 21; ++i) {
      const size_t j = static_cast<size_t>(msraToHandView21()[static_cast<size_t>(i)]);
      xyz.row(i) << values[3 * j], -values[3 * j + 1], -values[3 * j + 2];  // y up, z negative -> y down, z forward
    }
    io::checkGroundTruth(xyz, where);
    joints_.push_back(xyz);
  }
  if (nextLine()) {
    throw Error(labels + ": line " + std::to_string(number) + ": more frames than the " + std::to_string(count) +
                " the first line says");
  }
}

CameraIntrinsics MsraRecording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Msra); }
std::string MsraRecording::jointLayout() const { return JointLayout::handView21().name; }

DepthFrame MsraRecording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  const std::string& path = files_[static_cast<size_t>(index)];
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": missing or unreadable");
  std::int32_t header[6];
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) throw Error(path + ": shorter than its 24-byte header");
  const CameraIntrinsics K = intrinsics();
  const int width = header[0], height = header[1], left = header[2], top = header[3], right = header[4],
            bottom = header[5];
  if (width != K.width || height != K.height) {
    throw Error(path + ": says " + std::to_string(width) + "x" + std::to_string(height) + ", MSRA frames are 320x240");
  }
  if (left < 0 || top < 0 || right > width || bottom > height || left >= right || top >= bottom) {
    throw Error(path + ": its hand box lies outside the image");
  }
  const size_t boxWidth = static_cast<size_t>(right - left), boxHeight = static_cast<size_t>(bottom - top);
  const std::uint64_t expected = sizeof header + boxWidth * boxHeight * sizeof(float),
                      size = FileSystem::fileSize(path);
  if (size > expected) {
    throw Error(path + ": holds " + std::to_string(size) + " bytes, its header's " + std::to_string(boxWidth) + "x" +
                std::to_string(boxHeight) + " hand box " + std::to_string(expected));
  }
  std::vector<float> box(boxWidth * boxHeight);
  if (!in.read(reinterpret_cast<char*>(box.data()), static_cast<std::streamsize>(box.size() * sizeof(float)))) {
    throw Error(path + ": truncated (the hand box needs " + std::to_string(box.size() * 4) + " bytes of depth)");
  }
  DepthFrame f;
  f.name = FileSystem::fileName(path);
  f.intrinsics = K;
  f.depthMm.assign(static_cast<size_t>(width) * height, 0.0f);
  for (size_t v = 0; v < boxHeight; ++v) {
    for (size_t u = 0; u < boxWidth; ++u) {
      const float d = box[v * boxWidth + u];
      if (!std::isfinite(d) || d < 0)
        throw Error(path + ": depth at box pixel (" + std::to_string(u) + ", " + std::to_string(v) + ") is invalid");
      f.depthMm[(v + static_cast<size_t>(top)) * static_cast<size_t>(width) + u + static_cast<size_t>(left)] = d;
    }
  }
  f.groundTruthXyzMm = joints_[static_cast<size_t>(index)];
  f.layoutName = jointLayout();
  return f;
}

}  // namespace hv
