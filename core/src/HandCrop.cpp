// The official crop (crop_area_3d with docom=False), reproduced with its integer rules.
#include "hv/core/HandCrop.h"

#include "hv/core/Error.h"

#include <algorithm>
#include <cmath>

namespace hv {

HandCrop HandCrop::fromFrame(const DepthFrame& frame, const Eigen::Vector3d& centreUvd, const Eigen::Vector3d& cubeMm) {
  const std::string who = frame.name.empty() ? std::string("depth frame") : frame.name;
  const CameraIntrinsics& K = frame.intrinsics;
  const int width = K.width, height = K.height;
  if (frame.depthMm.size() != static_cast<size_t>(width) * height || width <= 0) {
    throw Error(who + ": depth buffer does not match the camera's " + std::to_string(width) + "x" +
                std::to_string(height) + " image");
  }
  const double u = centreUvd.x(), v = centreUvd.y(), z = centreUvd.z();
  if (!centreUvd.allFinite() || !(z > 0)) throw Error(who + ": hand centre must be finite with a positive depth");
  if (!cubeMm.allFinite() || !(cubeMm.minCoeff() > 0)) throw Error(who + ": crop cube must be positive");

  const int xstart = static_cast<int>(std::floor(u - cubeMm.x() * K.fx / (2 * z)));
  const int xend = static_cast<int>(std::floor(u + cubeMm.x() * K.fx / (2 * z)));
  const int ystart = static_cast<int>(std::floor(v - cubeMm.y() * K.fy / (2 * z)));
  const int yend = static_cast<int>(std::floor(v + cubeMm.y() * K.fy / (2 * z)));
  const double zstart = z - cubeMm.z() / 2, zend = z + cubeMm.z() / 2;
  const int wb = xend - xstart, hb = yend - ystart;
  if (wb <= 0 || hb <= 0) throw Error(who + ": the crop window around the hand centre is empty");

  // Python's round() is half-to-even, as is nearbyint in the default rounding mode.
  int w, h;
  if (wb > hb) {
    w = kSize;
    h = static_cast<int>(std::nearbyint(static_cast<double>(hb) * kSize / wb));
  } else {
    w = static_cast<int>(std::nearbyint(static_cast<double>(wb) * kSize / hb));
    h = kSize;
  }
  w = std::max(w, 1);
  h = std::max(h, 1);
  const int xoff = static_cast<int>(std::floor(kSize / 2.0 - w / 2.0));
  const int yoff = static_cast<int>(std::floor(kSize / 2.0 - h / 2.0));

  // OpenCV's INTER_NEAREST: src = floor(dst * (1 / (dst_len / src_len))), clamped to the last source pixel.
  const double ifx = 1.0 / (static_cast<double>(w) / wb), ify = 1.0 / (static_cast<double>(h) / hb);

  HandCrop crop;
  crop.centreUvd = centreUvd;
  crop.centreXyzMm = K.uvdToXyz(centreUvd);
  crop.cubeMm = cubeMm;
  crop.depthMm.assign(static_cast<size_t>(kSize) * kSize, 0.0f);
  int valid = 0;
  for (int dy = 0; dy < h; ++dy) {
    const int sy = std::min(static_cast<int>(std::floor(dy * ify)), hb - 1);
    const int y = ystart + sy;
    if (y < 0 || y >= height) continue;  // zero padding outside the image
    for (int dx = 0; dx < w; ++dx) {
      const int sx = std::min(static_cast<int>(std::floor(dx * ifx)), wb - 1);
      const int x = xstart + sx;
      if (x < 0 || x >= width) continue;
      const float d = frame.depthMm[static_cast<size_t>(y) * width + x];
      if (d == 0 || d < zstart || d > zend) continue;
      crop.depthMm[static_cast<size_t>(yoff + dy) * kSize + xoff + dx] = d;
      ++valid;
    }
  }
  crop.validPixels = valid;
  const double minValid = std::max(40.0, 0.01 * kSize * kSize);
  if (valid < minValid) {
    throw Error(who + ": no valid hand in the crop: " + std::to_string(valid) + " pixels inside the cube around (u " +
                std::to_string(u) + ", v " + std::to_string(v) + ", d " + std::to_string(z) + " mm), at least " +
                std::to_string(static_cast<int>(std::ceil(minValid))) + " needed");
  }

  const double s = static_cast<double>(kSize) / std::max(wb, hb);
  crop.cropTrans << static_cast<float>(s), 0.0f, static_cast<float>(xoff - s * xstart),  //
      0.0f, static_cast<float>(s), static_cast<float>(yoff - s * ystart),                //
      0.0f, 0.0f, 1.0f;
  return crop;
}

float HandCrop::normalizedDepth(float depth) const {
  const float zc = static_cast<float>(centreUvd.z()), half = static_cast<float>(cubeMm.z() / 2);
  if (depth < 1e-3f) depth = zc + half;  // background becomes +1
  return (depth - zc) / half;
}

float HandCrop::depthFromNormalized(float normalized) const {
  return normalized * static_cast<float>(cubeMm.z() / 2) + static_cast<float>(centreUvd.z());
}

std::vector<float> HandCrop::normalized(const std::vector<float>& mapMm) const {
  std::vector<float> out(mapMm.size());
  std::transform(mapMm.begin(), mapMm.end(), out.begin(), [this](float d) { return normalizedDepth(d); });
  return out;
}

Eigen::Vector2d HandCrop::originalToCrop(const Eigen::Vector2d& uv) const {
  return {cropTrans(0, 0) * uv.x() + cropTrans(0, 2), cropTrans(1, 1) * uv.y() + cropTrans(1, 2)};
}

Eigen::Vector2d HandCrop::cropToOriginal(const Eigen::Vector2d& uvCrop) const {
  return {(uvCrop.x() - cropTrans(0, 2)) / cropTrans(0, 0), (uvCrop.y() - cropTrans(1, 2)) / cropTrans(1, 1)};
}

}  // namespace hv
