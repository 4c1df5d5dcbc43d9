// Plain per-(frame, view) rendering parameters, shared verbatim by the CPU and CUDA renderers.
#pragma once

namespace hv {

// All doubles, so that a batch can travel as an (F, V, 19) float64 tensor and both renderers do the
// same IEEE arithmetic (the CUDA kernels are built without FMA contraction) and give the same integers.
struct ViewRenderParams {
  double rotation[9];  // row-major Ry(a) Rx(e)
  double centre[3];    // rotation centre c, original camera (mm)
  double fx, fy, u0, v0;
  double cropScale, cropTx, cropTy;  // crop_trans: uc = s*u + tx, vc = s*v + ty
};
static_assert(sizeof(ViewRenderParams) == 19 * sizeof(double), "ViewRenderParams must stay a flat double array");

}  // namespace hv
