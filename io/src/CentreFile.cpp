#include "hv/io/CentreFile.h"

#include "hv/core/Error.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hv {

CentreFile CentreFile::read(const std::string& path, int frames) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the centre file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, frames);
}

CentreFile CentreFile::parse(const std::string& text, const std::string& path, int frames) {
  CentreFile file;
  file.path_ = path;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) {
      // Blank lines at the end are what editors leave; a blank line among the centres would shift every
      // later frame onto its neighbour's centre.
      std::string rest;
      bool more = false;
      while (std::getline(lines, rest)) more = more || rest.find_first_not_of(" \t\r") != std::string::npos;
      if (more) throw Error(path + ":" + std::to_string(number) + ": empty line (expected 'x y z' in mm or 'invalid')");
      break;
    }
    if (first == "invalid") {
      file.centres_.emplace_back(std::nullopt);
      continue;
    }
    Eigen::Vector3d xyz;
    std::istringstream all(line);
    std::string extra;
    if (!(all >> xyz.x() >> xyz.y() >> xyz.z()) || (all >> extra) || !xyz.allFinite() || !(xyz.z() > 0)) {
      throw Error(path + ":" + std::to_string(number) + ": expected 'x y z' in mm with z > 0, or 'invalid', got '" +
                  line.substr(0, 80) + "'");
    }
    file.centres_.emplace_back(xyz);
  }
  if (file.lines() < frames) {
    throw Error(path + ": has " + std::to_string(file.lines()) + " centre lines, but the recording has " +
                std::to_string(frames) + " frames (one line per frame)");
  }
  return file;
}

const std::optional<Eigen::Vector3d>& CentreFile::worldMm(int index) const {
  if (index < 0 || index >= lines()) {
    throw Error(path_ + ": no line for frame " + std::to_string(index) + " (it has " + std::to_string(lines()) + ")");
  }
  return centres_[static_cast<size_t>(index)];
}

std::optional<Eigen::Vector3d> CentreFile::uvd(int index, const CameraIntrinsics& camera) const {
  const auto& c = worldMm(index);
  if (!c) return std::nullopt;
  // V2V-PoseNet's world2pixel: the image centre as principal point, y up.
  return Eigen::Vector3d(c->x() * camera.fx / c->z() + camera.width / 2.0,
                         camera.height / 2.0 - c->y() * camera.fy / c->z(), c->z());
}

}  // namespace hv
