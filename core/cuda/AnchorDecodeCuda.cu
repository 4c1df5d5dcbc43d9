// A2J's decoding (method.md §4) and, when asked, the teacher's input maps (§5.1), in one pass over the three
// heads' raw channels-last outputs. Through LibTorch the same work is a dozen kernels (the flattening
// permutes, fp32 copies, a softmax over a strided axis, products and sums, the teacher's stack and permute)
// that read and write each view's head outputs about twenty times over.
#include "ElementToFloat.cuh"

#include <cuda_bf16.h>
#include <cuda_fp16.h>
#include <cuda_runtime.h>

#include <cmath>

namespace hv {
namespace {

constexpr int kAnchorsPerCell = 16;  // 4 x 4 anchors in every 16 x 16 pixel cell

// The running softmax sums of one joint over some anchors: the largest logit seen and, scaled by
// exp(-largest), the sums of e = exp(logit) times 1, the anchor's row, its column, the two offsets, the depth.
struct Sums {
  float largest = -INFINITY;
  float v[6] = {0, 0, 0, 0, 0, 0};

  __device__ void add(float logit, const float (&x)[6]) {
    if (logit > largest) {  // a NaN is never larger; its e below turns every sum into NaN, as LibTorch's softmax
      const float scale = expf(largest - logit);
      for (float& s : v) s *= scale;
      largest = logit;
    }
    const float e = expf(logit - largest);
    for (int k = 0; k < 6; ++k) v[k] += e * x[k];
  }
  __device__ void merge(const Sums& o) {
    const float top = fmaxf(largest, o.largest);
    // Sums of no anchor (largest still -inf) weigh nothing; all -inf stays 0 / 0 = NaN, as LibTorch's.
    const float mine = largest == -INFINITY ? 0.0f : expf(largest - top);
    const float theirs = o.largest == -INFINITY ? 0.0f : expf(o.largest - top);
    for (int k = 0; k < 6; ++k) v[k] = v[k] * mine + o.v[k] * theirs;
    largest = top;
  }
};

// One block a view. Thread 16j + a of a group: joint j, anchor a, in every `groups`-th cell from the group's
// first; head channel a*J + j (cls, depth) and 2(a*J + j) + k (regression). The groups give a one-view batch
// enough loads in flight. Inputs (views, cells, cells, channels); row h, column w of a cell.
template <typename T>
__global__ void decodeAnchors(const T* __restrict__ cls, const T* __restrict__ reg, const T* __restrict__ dep,
                              int joints, int cells, float* __restrict__ jointsOut, float* __restrict__ anchorJointsOut,
                              float4* __restrict__ maps) {
  extern __shared__ Sums partial[];  // [group][joint]
  const int groupSize = (kAnchorsPerCell * joints + 31) / 32 * 32, groups = blockDim.x / groupSize;
  const int group = threadIdx.x / groupSize, lane = threadIdx.x % groupSize;
  const int view = blockIdx.x, j = lane / kAnchorsPerCell, a = lane % kAnchorsPerCell;
  const bool mine = j < joints;  // a group is whole warps; its last threads may have no joint
  const int channels = kAnchorsPerCell * joints, c = a * joints + j, spatial = cells * cells;
  const long long base = static_cast<long long>(view) * spatial * channels;

  // anchor = (16h + P[a / 4], 16w + P[a % 4]), P = {2, 6, 10, 14}: the official transposed layout
  const float pRow = 2.0f + 4.0f * (a / 4), pColumn = 2.0f + 4.0f * (a % 4);
  Sums sums;
  if (mine) {
#pragma unroll 4
    for (int s = group; s < spatial; s += groups) {
      const int h = s / cells, w = s % cells;
      const long long at = base + static_cast<long long>(s) * channels + c;
      const float logit = toFloat(cls[at]), offsetRow = toFloat(reg[2 * at]), offsetColumn = toFloat(reg[2 * at + 1]),
                  depth = toFloat(dep[at]);
      sums.add(logit, {1.0f, 16.0f * h + pRow, 16.0f * w + pColumn, offsetRow, offsetColumn, depth});
      // The teacher's map of (view, joint): channel 4a + t, spatially transposed (map[w][h]), channels last.
      if (maps)
        maps[((static_cast<long long>(view) * joints + j) * cells + w) * cells * kAnchorsPerCell + h * kAnchorsPerCell +
             a] = make_float4(logit, offsetRow, offsetColumn, depth);
    }
  }
  // Over the 16 anchors of a joint: 16 adjacent lanes of a warp.
  for (int offset = kAnchorsPerCell / 2; offset > 0; offset /= 2) {
    Sums other;
    other.largest = __shfl_xor_sync(0xffffffffu, sums.largest, offset, 16);
    for (int k = 0; k < 6; ++k) other.v[k] = __shfl_xor_sync(0xffffffffu, sums.v[k], offset, 16);
    sums.merge(other);
  }
  if (mine && a == 0) partial[group * joints + j] = sums;
  __syncthreads();
  if (group != 0 || !mine || a != 0) return;
  for (int g = 1; g < groups; ++g) sums.merge(partial[g * joints + j]);
  const long long out = static_cast<long long>(view) * joints + j;
  const float* v = sums.v;  // v[0] is the softmax's denominator
  anchorJointsOut[2 * out] = v[1] / v[0];
  anchorJointsOut[2 * out + 1] = v[2] / v[0];
  jointsOut[3 * out] = (v[1] + v[3]) / v[0];
  jointsOut[3 * out + 1] = (v[2] + v[4]) / v[0];
  jointsOut[3 * out + 2] = v[5] / v[0];
}

template <typename T>
cudaError_t launch(const void* cls, const void* reg, const void* dep, int views, int joints, int cells,
                   float* jointsOut, float* anchorJointsOut, float* maps, cudaStream_t stream) {
  if (views == 0) return cudaSuccess;
  const int groupSize = (kAnchorsPerCell * joints + 31) / 32 * 32, groups = 1024 / groupSize;
  decodeAnchors<T><<<views, groups * groupSize, groups * joints * sizeof(Sums), stream>>>(
      static_cast<const T*>(cls), static_cast<const T*>(reg), static_cast<const T*>(dep), joints, cells, jointsOut,
      anchorJointsOut, reinterpret_cast<float4*>(maps));
  return cudaGetLastError();
}

}  // namespace

// Heads (views, cells, cells, 16J) and (views, cells, cells, 32J) in memory; outputs fp32: joints (views, J, 3),
// anchor joints (views, J, 2), maps (views * J, cells, cells, 64) or null, 16-byte aligned. J at most 64.
// elementType: 0 float32, 1 float16, 2 bfloat16.
cudaError_t decodeAnchorsCuda(const void* cls, const void* reg, const void* dep, int elementType, int views, int joints,
                              int cells, float* jointsOut, float* anchorJointsOut, float* maps, cudaStream_t stream) {
  if (joints < 1 || joints > 64) return cudaErrorInvalidValue;
  switch (elementType) {
    case 0:
      return launch<float>(cls, reg, dep, views, joints, cells, jointsOut, anchorJointsOut, maps, stream);
    case 1:
      return launch<__half>(cls, reg, dep, views, joints, cells, jointsOut, anchorJointsOut, maps, stream);
    case 2:
      return launch<__nv_bfloat16>(cls, reg, dep, views, joints, cells, jointsOut, anchorJointsOut, maps, stream);
    default:
      return cudaErrorInvalidValue;
  }
}

}  // namespace hv
