#include "hv/io/CropOutlierFilter.h"

#include "hv/core/Error.h"

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace hv {

CropOutlierFilterOptions::Method CropOutlierFilterOptions::methodFromName(const std::string& name) {
  if (name == "none") return Method::None;
  if (name == "statistical") return Method::Statistical;
  if (name == "radius") return Method::Radius;
  throw Error("unknown outlier filter '" + name + "' (known: none, statistical, radius)");
}

int CropOutlierFilter::apply(HandCrop& crop, const CameraIntrinsics& K, const CropOutlierFilterOptions& o) {
  if (o.method == CropOutlierFilterOptions::Method::None) return 0;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> pixel;  // the crop pixel of each point
  for (int i = 0; i < HandCrop::kSize * HandCrop::kSize; ++i) {
    const float d = crop.depthMm[static_cast<size_t>(i)];
    if (d <= 0) continue;
    const Eigen::Vector2d uv = crop.cropToOriginal({double(i % HandCrop::kSize), double(i / HandCrop::kSize)});
    const Eigen::Vector3d p = K.uvdToXyz({uv.x(), uv.y(), double(d)});
    cloud->emplace_back(float(p.x()), float(p.y()), float(p.z()));
    pixel.push_back(i);
  }
  if (cloud->size() < 2) return 0;
  pcl::Indices kept;
  if (o.method == CropOutlierFilterOptions::Method::Statistical) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> f;
    f.setInputCloud(cloud);
    f.setMeanK(o.meanNeighbours);
    f.setStddevMulThresh(o.stddevFactor);
    f.filter(kept);
  } else {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> f;
    f.setInputCloud(cloud);
    f.setRadiusSearch(o.radiusMm);
    f.setMinNeighborsInRadius(o.minNeighbours);
    f.filter(kept);
  }
  std::vector<char> keep(pixel.size(), 0);
  for (int k : kept) keep[static_cast<size_t>(k)] = 1;
  int removed = 0;
  for (size_t k = 0; k < pixel.size(); ++k) {
    if (keep[k]) continue;
    crop.depthMm[static_cast<size_t>(pixel[k])] = 0;
    ++removed;
  }
  crop.validPixels -= removed;
  return removed;
}

}  // namespace hv
