#include "CudaKernelTensor.h"

namespace hv {

bool isCudaKernelTensor(const at::Tensor& t, at::MemoryFormat format) {
#if defined(HV_HAVE_CUDA) && defined(HV_TORCH_CUDA)
  const at::ScalarType type = t.scalar_type();
  return t.is_cuda() && t.dim() == 4 && (type == at::kFloat || type == at::kHalf || type == at::kBFloat16) &&
         t.is_contiguous(format);
#else
  (void)t;
  (void)format;
  return false;
#endif
}

int cudaKernelElementType(at::ScalarType type) { return type == at::kFloat ? 0 : type == at::kHalf ? 1 : 2; }

}  // namespace hv
