// hv_io built without PCL (the GPU machine): no point-cloud files, no outlier filter.
#include "hv/core/Error.h"
#include "hv/io/CropOutlierFilter.h"
#include "hv/io/PointCloudFile.h"

namespace hv {
namespace {
[[noreturn]] void unavailable(const std::string& what) {
  throw Error(what + ": this build of HandView has no point-cloud library (built without PCL)");
}
}  // namespace

CropOutlierFilterOptions::Method CropOutlierFilterOptions::methodFromName(const std::string& name) {
  if (name == "none") return Method::None;
  unavailable("outlier filter '" + name + "'");
}
int CropOutlierFilter::apply(HandCrop&, const CameraIntrinsics&, const CropOutlierFilterOptions& o) {
  if (o.method != CropOutlierFilterOptions::Method::None) unavailable("the outlier filter");
  return 0;
}
std::vector<Eigen::Vector3f> PointCloudFile::fromFrame(const DepthFrame&) { unavailable("point clouds"); }
std::vector<Eigen::Vector3f> PointCloudFile::fromCrop(const HandCrop&, const CameraIntrinsics&) {
  unavailable("point clouds");
}
std::vector<Eigen::Vector3f> PointCloudFile::downsampled(const std::vector<Eigen::Vector3f>&, float) {
  unavailable("point clouds");
}
void PointCloudFile::write(const std::string& path, const std::vector<Eigen::Vector3f>&) { unavailable(path); }
std::vector<Eigen::Vector3f> PointCloudFile::read(const std::string& path) { unavailable(path); }

}  // namespace hv
