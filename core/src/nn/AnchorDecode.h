// Internal to hv_core: A2J's decoding of the folded networks' raw head outputs, and the teacher's input maps.
#pragma once

#include "nn/A2J.h"

namespace hv::nn {

struct DecodedHeads {
  torch::Tensor joints;        // (V, J, 3) fp32, as A2JOutput::joints
  torch::Tensor anchorJoints;  // (V, J, 2) fp32, as A2JOutput::anchorJoints
  torch::Tensor teacherMaps;   // (V*J, 64, 11, 11) fp32, TeacherConfidenceNetImpl::encoderInput's, if asked for
};

// The heads' raw outputs (V, 16J, 11, 11), (V, 32J, 11, 11), (V, 16J, 11, 11) of `a2j`'s shape. Channels-last
// CUDA heads go to our kernel (core/cuda/AnchorDecodeCuda.cu), whose maps are channels-last; everything else
// to A2JImpl::decode and TeacherConfidenceNetImpl::encoderInput.
DecodedHeads decodeHeads(const A2JImpl& a2j, const torch::Tensor& classification, const torch::Tensor& regression,
                         const torch::Tensor& depth, bool teacherMaps);
bool anchorDecodeHasKernelFor(const torch::Tensor& head);  // false in CPU builds

}  // namespace hv::nn
