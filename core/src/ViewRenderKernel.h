// The per-point arithmetic of the renderer, compiled identically for the CPU and the GPU.
#pragma once

#include "hv/core/ViewRenderParams.h"

#include <math.h>

#ifdef __CUDACC__
#define HV_HOST_DEVICE __host__ __device__ __forceinline__
#else
#define HV_HOST_DEVICE inline
#endif

namespace hv {
namespace render {

constexpr int kSize = 176;

// Crop pixel (uc, vc) with integer depth d (mm) -> target pixel index in the virtual view, or -1 when it
// falls outside the crop or behind the camera; *zOut gets the rounded virtual depth. The official code
// rounds u', v', z' half-to-even (torch.round); rint does the same in the default rounding mode.
HV_HOST_DEVICE int projectCropPixel(const ViewRenderParams& p, int uc, int vc, int d, int* zOut) {
  const double u = (uc - p.cropTx) / p.cropScale;
  const double v = (vc - p.cropTy) / p.cropScale;
  const double z = d;
  const double x = (u - p.u0) * z / p.fx - p.centre[0];
  const double y = (v - p.v0) * z / p.fy - p.centre[1];
  const double w = z - p.centre[2];
  const double xv = p.rotation[0] * x + p.rotation[1] * y + p.rotation[2] * w + p.centre[0];
  const double yv = p.rotation[3] * x + p.rotation[4] * y + p.rotation[5] * w + p.centre[1];
  const double zv = p.rotation[6] * x + p.rotation[7] * y + p.rotation[8] * w + p.centre[2];
  const double zr = rint(zv);
  if (!(zr >= 1)) return -1;  // behind (or on) the camera plane: never drawn
  const double ur = rint(p.cropScale * (p.fx * xv / zv + p.u0) + p.cropTx);
  const double vr = rint(p.cropScale * (p.fy * yv / zv + p.v0) + p.cropTy);
  if (!(ur >= 0 && ur < kSize && vr >= 0 && vr < kSize)) return -1;
  *zOut = static_cast<int>(zr);
  return static_cast<int>(vr) * kSize + static_cast<int>(ur);
}

}  // namespace render
}  // namespace hv
