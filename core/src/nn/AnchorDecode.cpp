#include "nn/AnchorDecode.h"

#include "CudaKernelTensor.h"
#include "hv/core/Error.h"
#include "nn/TeacherConfidenceNet.h"

#include <ATen/ATen.h>

#include <cstdint>
#include <string>

#ifdef HV_HAVE_CUDA
#include <cuda_runtime.h>
#ifdef HV_TORCH_CUDA
#include <c10/cuda/CUDAStream.h>
#endif
namespace hv {
cudaError_t decodeAnchorsCuda(const void* cls, const void* reg, const void* dep, int elementType, int views, int joints,
                              int cells, float* jointsOut, float* anchorJointsOut, float* maps, cudaStream_t stream);
}
#endif

namespace hv::nn {

bool anchorDecodeHasKernelFor(const torch::Tensor& head) {
  return isCudaKernelTensor(head, at::MemoryFormat::ChannelsLast);
}

DecodedHeads decodeHeads(const A2JImpl& a2j, const torch::Tensor& classification, const torch::Tensor& regression,
                         const torch::Tensor& depth, bool teacherMaps) {
  const std::int64_t joints = a2j.jointCount();
  DecodedHeads out;
#if defined(HV_HAVE_CUDA) && defined(HV_TORCH_CUDA)
  const bool sameType =
      regression.scalar_type() == classification.scalar_type() && depth.scalar_type() == classification.scalar_type();
  if (sameType && anchorDecodeHasKernelFor(classification) && anchorDecodeHasKernelFor(regression) &&
      anchorDecodeHasKernelFor(depth) && joints <= 64 && classification.size(2) == classification.size(3)) {
    const std::int64_t views = classification.size(0), cells = classification.size(2);
    const at::TensorOptions f32 = classification.options().dtype(at::kFloat);
    out.joints = at::empty({views, joints, 3}, f32);
    out.anchorJoints = at::empty({views, joints, 2}, f32);
    if (teacherMaps) {
      out.teacherMaps =
          at::empty({views * joints, 4 * 16, cells, cells}, f32.memory_format(at::MemoryFormat::ChannelsLast));
    }
    // LibTorch's current stream, so that the launch orders with its kernels and joins a graph capture.
    const cudaError_t status =
        decodeAnchorsCuda(classification.data_ptr(), regression.data_ptr(), depth.data_ptr(),
                          cudaKernelElementType(classification.scalar_type()), static_cast<int>(views),
                          static_cast<int>(joints), static_cast<int>(cells), out.joints.data_ptr<float>(),
                          out.anchorJoints.data_ptr<float>(), teacherMaps ? out.teacherMaps.data_ptr<float>() : nullptr,
                          c10::cuda::getCurrentCUDAStream(classification.device().index()).stream());
    if (status != cudaSuccess) {
      throw Error(std::string("A2J decoding: CUDA launch failed: ") + cudaGetErrorString(status));
    }
    return out;
  }
#endif
  const A2JOutput decoded =
      a2j.decode(A2JImpl::flattenHead(classification, joints, 1), A2JImpl::flattenHead(regression, joints, 2),
                 A2JImpl::flattenHead(depth, joints, 1));
  out.joints = decoded.joints;
  out.anchorJoints = decoded.anchorJoints;
  if (teacherMaps) {
    out.teacherMaps = TeacherConfidenceNetImpl::encoderInput(
        decoded.classification.unsqueeze(1), decoded.regression.unsqueeze(1), decoded.depth.unsqueeze(1));
  }
  return out;
}

}  // namespace hv::nn
