// The camera a bare depth image gets from its size; needs no image codec.
#include "hv/io/DepthImageFile.h"

namespace hv {

CameraIntrinsics DepthImageFile::cameraForSize(int width, int height) {
  for (Dataset d : {Dataset::Nyu, Dataset::Icvl}) {
    const CameraIntrinsics K = CameraIntrinsics::preset(d);
    if (K.width == width && K.height == height) return K;
  }
  CameraIntrinsics K = CameraIntrinsics::preset(Dataset::Generic);
  K.width = width;
  K.height = height;
  K.u0 = width / 2.0;
  K.v0 = height / 2.0;
  return K;
}

}  // namespace hv
