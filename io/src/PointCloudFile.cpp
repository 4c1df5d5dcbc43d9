#include "hv/io/PointCloudFile.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hv {
namespace {
pcl::PointCloud<pcl::PointXYZ> toPcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3f& p : points) cloud.emplace_back(p.x(), p.y(), p.z());
  return cloud;
}

// PCL sizes its buffer from the header's point count before it reads a point: a count the file cannot hold
// (every point takes at least a byte, in any encoding) is refused here first.
void checkClaimedPoints(const std::string& path, bool pcd) {
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t size = FileSystem::fileSize(path);
  std::string line;
  for (int lines = 0; lines < 64 && std::getline(in, line); ++lines) {
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == (pcd ? "DATA" : "end_header")) return;
    std::vector<std::string> values;
    for (std::string v; fields >> v;) values.push_back(v);
    const bool count = pcd ? key == "POINTS" || key == "WIDTH" || key == "HEIGHT"
                           : key == "element" && values.size() == 2 && values[0] == "vertex";
    if (!count || values.empty()) continue;
    const std::string& text = values.back();
    char* end = nullptr;
    const double claimed = std::strtod(text.c_str(), &end);
    if (*end != '\0' || !(claimed >= 0) || claimed > static_cast<double>(size)) {
      throw Error(path + ": its header claims " + text + " points, more than its " + std::to_string(size) +
                  " bytes can hold");
    }
  }
}

}  // namespace

std::vector<Eigen::Vector3f> PointCloudFile::fromFrame(const DepthFrame& frame) {
  std::vector<Eigen::Vector3f> points;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      const float d = frame.at(u, v);
      if (d > 0) points.push_back(frame.intrinsics.uvdToXyz({double(u), double(v), double(d)}).cast<float>());
    }
  }
  return points;
}

std::vector<Eigen::Vector3f> PointCloudFile::fromCrop(const HandCrop& crop, const CameraIntrinsics& K) {
  std::vector<Eigen::Vector3f> points;
  for (int v = 0; v < HandCrop::kSize; ++v) {
    for (int u = 0; u < HandCrop::kSize; ++u) {
      const float d = crop.depthMm[static_cast<size_t>(v) * HandCrop::kSize + u];
      if (d <= 0) continue;
      const Eigen::Vector2d original = crop.cropToOriginal({double(u), double(v)});
      points.push_back(K.uvdToXyz({original.x(), original.y(), double(d)}).cast<float>());
    }
  }
  return points;
}

std::vector<Eigen::Vector3f> PointCloudFile::downsampled(const std::vector<Eigen::Vector3f>& points, float leafMm) {
  if (!(leafMm > 0)) throw Error("the voxel size must be positive");
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(toPcl(points)));
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(leafMm, leafMm, leafMm);
  pcl::PointCloud<pcl::PointXYZ> out;
  grid.filter(out);
  std::vector<Eigen::Vector3f> result;
  for (const pcl::PointXYZ& p : out) result.emplace_back(p.x, p.y, p.z);
  return result;
}

void PointCloudFile::write(const std::string& path, const std::vector<Eigen::Vector3f>& points) {
  const std::string ext = FileSystem::extension(path);
  if (ext != ".pcd" && ext != ".ply") throw Error(path + ": point clouds are written as .pcd or .ply");
  if (points.empty()) throw Error(path + ": the point cloud is empty (no hand in the crop?)");
  const pcl::PointCloud<pcl::PointXYZ> cloud = toPcl(points);
  const std::string temporary = AtomicFile::temporaryPath(path, ".part" + ext);
  const int status =
      ext == ".pcd" ? pcl::io::savePCDFileBinary(temporary, cloud) : pcl::io::savePLYFileBinary(temporary, cloud);
  if (status != 0) AtomicFile::abandon(temporary, path, "PCL could not write the point cloud");
  AtomicFile::commit(temporary, path);
}

std::vector<Eigen::Vector3f> PointCloudFile::read(const std::string& path) {
  if (!FileSystem::isFile(path)) throw Error(path + ": no such file");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const std::string ext = FileSystem::extension(path);
  if (ext == ".pcd" || ext == ".ply") checkClaimedPoints(path, ext == ".pcd");
  const int status = ext == ".pcd"   ? pcl::io::loadPCDFile(path, cloud)
                     : ext == ".ply" ? pcl::io::loadPLYFile(path, cloud)
                                     : -2;
  if (status == -2) throw Error(path + ": not a .pcd or .ply file");
  if (status < 0) throw Error(path + ": PCL could not read it (truncated or corrupt?)");
  std::vector<Eigen::Vector3f> out;
  for (const pcl::PointXYZ& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace hv
