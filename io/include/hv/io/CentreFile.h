// Per-frame hand centres from a text file, as V2V-PoseNet published them for NYU, ICVL and MSRA
// (center_test_refined.txt, ...) and A2J consumes them: one line per frame, "x y z" in mm, or "invalid"
// for a frame without one. Format in docs/hand-locator.md.
#pragma once

#include "hv/core/CameraIntrinsics.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace hv {

class CentreFile {
 public:
  // Reads and checks every line; hv::Error naming the file (and the line) when a line is neither three
  // numbers with a positive depth nor "invalid", or when the file has fewer lines than `frames`.
  static CentreFile read(const std::string& path, int frames);
  // Parses `text` as if it were the file `path` (what read() does after reading it).
  static CentreFile parse(const std::string& text, const std::string& path, int frames);

  const std::string& path() const { return path_; }
  int lines() const { return static_cast<int>(centres_.size()); }
  // Frame `index`'s centre in V2V-PoseNet's world coordinates (mm; y up, origin on the image centre's ray);
  // nullopt for an "invalid" line.
  const std::optional<Eigen::Vector3d>& worldMm(int index) const;
  // The same centre in the image (u, v pixels, depth mm), as V2V-PoseNet's world2pixel maps it.
  std::optional<Eigen::Vector3d> uvd(int index, const CameraIntrinsics& camera) const;

 private:
  std::string path_;
  std::vector<std::optional<Eigen::Vector3d>> centres_;
};

}  // namespace hv
