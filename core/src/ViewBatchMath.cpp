#include "ViewBatchMath.h"

#include <torch/torch.h>

namespace hv::batch {
namespace {
// Field `index` of ViewRenderParams (see ViewRenderParams.h) as (B, V, 1).
torch::Tensor field(const torch::Tensor& p, int index) { return p.select(-1, index).unsqueeze(-1); }
enum : int { kCentre = 9, kFx = 12, kFy = 13, kU0 = 14, kV0 = 15, kScale = 16, kTx = 17, kTy = 18 };

torch::Tensor rotation(const torch::Tensor& p) { return p.slice(-1, 0, 9).reshape({p.size(0), p.size(1), 3, 3}); }
torch::Tensor centre(const torch::Tensor& p) { return p.slice(-1, kCentre, kCentre + 3).unsqueeze(2); }
}  // namespace

torch::Tensor cropToOriginal(const torch::Tensor& joints, const ViewBatchGeometry& g) {
  const torch::Tensor& p = g.params;
  const torch::Tensor u = (joints.select(-1, 0) - field(p, kTx)) / field(p, kScale);
  const torch::Tensor v = (joints.select(-1, 1) - field(p, kTy)) / field(p, kScale);
  const torch::Tensor z = joints.select(-1, 2) * g.half.view({-1, 1, 1}) + g.zc.view({-1, 1, 1});
  const torch::Tensor x = (u - field(p, kU0)) * z / field(p, kFx), y = (v - field(p, kV0)) * z / field(p, kFy);
  const torch::Tensor c = centre(p);
  return torch::matmul(torch::stack({x, y, z}, -1) - c, rotation(p)) + c;  // R^T (p - c) + c, as row vectors
}

torch::Tensor originalToCrop(const torch::Tensor& xyz, const ViewBatchGeometry& g) {
  const torch::Tensor& p = g.params;
  const torch::Tensor c = centre(p);
  const torch::Tensor q = torch::matmul(xyz.unsqueeze(1) - c, rotation(p).transpose(-1, -2)) + c;  // (B, V, J, 3)
  const torch::Tensor z = q.select(-1, 2);
  const torch::Tensor u = field(p, kFx) * q.select(-1, 0) / z + field(p, kU0);
  const torch::Tensor v = field(p, kFy) * q.select(-1, 1) / z + field(p, kV0);
  return torch::stack({field(p, kScale) * u + field(p, kTx), field(p, kScale) * v + field(p, kTy),
                       (z - g.zc.view({-1, 1, 1})) / g.half.view({-1, 1, 1})},
                      -1);
}

torch::Tensor meanJointError(const torch::Tensor& xyz, const torch::Tensor& truth) {
  return (xyz - truth).norm(2, -1).mean(-1);
}

torch::Tensor normalisedViews(const torch::Tensor& viewsMm, const ViewBatchGeometry& g) {
  const torch::Tensor zc = g.zc.view({-1, 1, 1, 1}).to(viewsMm.scalar_type());
  const torch::Tensor half = g.half.view({-1, 1, 1, 1}).to(viewsMm.scalar_type());
  const torch::Tensor filled = torch::where(viewsMm < 1e-3, (zc + half).expand_as(viewsMm), viewsMm);
  return ((filled - zc) / half)
      .reshape({viewsMm.size(0) * viewsMm.size(1), 1, viewsMm.size(2), viewsMm.size(3)})
      .expand({-1, 3, -1, -1})
      .contiguous();
}

}  // namespace hv::batch
