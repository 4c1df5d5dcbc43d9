// Camera presets and pinhole conversions.
#include "hv/core/CameraIntrinsics.h"

#include "hv/core/Error.h"

namespace hv {

std::string datasetName(Dataset dataset) {
  switch (dataset) {
    case Dataset::Nyu:
      return "nyu";
    case Dataset::Icvl:
      return "icvl";
    case Dataset::Hands2019:
      return "hands2019";
    case Dataset::Msra:
      return "msra";
    case Dataset::Generic:
      return "generic";
  }
  return "generic";
}

std::vector<std::string> datasetNames() { return {"nyu", "icvl", "hands2019", "msra", "generic"}; }

Dataset datasetFromName(const std::string& name) {
  for (Dataset d : {Dataset::Nyu, Dataset::Icvl, Dataset::Hands2019, Dataset::Msra, Dataset::Generic}) {
    if (datasetName(d) == name) return d;
  }
  throw Error("unknown dataset or camera preset '" + name + "' (known: nyu, icvl, hands2019, msra, generic)");
}

Eigen::Vector3d CameraIntrinsics::uvdToXyz(const Eigen::Vector3d& uvd) const {
  return {(uvd.x() - u0) * uvd.z() / fx, (uvd.y() - v0) * uvd.z() / fy, uvd.z()};
}

Eigen::Vector3d CameraIntrinsics::xyzToUvd(const Eigen::Vector3d& xyz) const {
  return {fx * xyz.x() / xyz.z() + u0, fy * xyz.y() / xyz.z() + v0, xyz.z()};
}

CameraIntrinsics CameraIntrinsics::preset(Dataset dataset) {
  switch (dataset) {
    case Dataset::Nyu:
      return {588.03, 587.07, 320, 240, 640, 480};
    // The official repository's ICVL camera (the evaluation toolkit uses 240.99/240.96 instead).
    case Dataset::Icvl:
      return {241.42, 241.42, 160, 120, 320, 240};
    // The challenge's published camera; the official config file for it is missing (method.md §1.1).
    case Dataset::Hands2019:
      return {475.065948, 475.065857, 315.944855, 245.287079, 640, 480};
    case Dataset::Msra:
      return {241.42, 241.42, 160, 120, 320, 240};
    // A typical 640x480 depth camera with about 65 degrees of horizontal field of view.
    case Dataset::Generic:
      return {500, 500, 320, 240, 640, 480};
  }
  return {500, 500, 320, 240, 640, 480};
}

double defaultCubeMm(Dataset dataset) {
  switch (dataset) {
    case Dataset::Nyu:
      return 280;
    case Dataset::Icvl:
      return 220;
    case Dataset::Hands2019:
      return 270;  // the official feeder's demo value; its config is missing
    case Dataset::Msra:
      return 200;
    case Dataset::Generic:
      return 250;
  }
  return 250;
}

double nyuTestCubeMm(int testFrameIndex) { return testFrameIndex >= 2440 ? 280.0 * 5.0 / 6.0 : 280.0; }

}  // namespace hv
