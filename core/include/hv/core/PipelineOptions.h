// How a Pipeline runs: the device and the switches of its batched CUDA path, one value that the command
// line and the studio both build.
#pragma once

#include "hv/core/Device.h"

#include <string>

namespace hv {

// Arithmetic of A2J in the batched CUDA path: fp32, or bf16/fp16 (convolutions in half precision; decoding,
// the selection networks, fusion and the view mappings in fp32). An fp16 batch whose poses overflow to
// NaN or infinity runs again in fp32.
enum class Precision { Float32, BFloat16, Float16 };
std::string precisionName(Precision p);  // "fp32", "bf16", "fp16"
Precision precisionFromName(const std::string& name);

// The switches matter on CUDA only; on the CPU a pipeline runs every frame eagerly in fp32 and reports so
// (Pipeline::batchPrecision() and the like give what runs, not what was asked).
struct PipelineOptions {
  Device device = Device::Cpu;
  Precision precision = Precision::Float32;  // of A2J in Pipeline::estimateBatch
  // Each batch shape (frames, selector, N, fusion) captured once as a CUDA graph and replayed after that,
  // where the build's LibTorch has CUDA (PyTorch's does, Debian's does not). The first batch of each shape
  // then costs cuDNN's algorithm search and a capture, which later batches win back (docs/performance.md);
  // off runs every kernel eagerly.
  bool cudaGraphs = false;
  // Convolution weights in channels-last (NHWC) order, which cuDNN's tensor-core kernels read
  // (docs/performance.md); off keeps NCHW. It changes the bundle's networks, so every pipeline sharing them.
  bool channelsLast = false;
  // estimateBatch with every batch norm folded into its convolution and convolution, bias, residual and
  // ReLU as one cuDNN kernel where cuDNN has one (faster than the modules: docs/performance.md). The
  // folded weights are copies, made on the first batch after the weights moved (device, memory layout) or
  // the precision changed: weights overwritten in place later need a new Pipeline. In fp16 the fused path
  // is also the closer to fp32 (docs/performance.md).
  bool fusedConvolutions = false;
  // Consecutive batches of startBatch take turns on this many CUDA streams (1 to 8), each with its own
  // graphs and memory, so that one fills the GPU's idle time between another's small kernels
  // (docs/performance.md), for that many times the memory.
  int batchesInFlight = 1;

  // The fastest set-up for `device` whose fused joints stay within 0.05 mm of fp32 on average (fp16 with
  // fused convolutions and channels-last; bf16 does not stay within it): docs/performance.md. Graphs stay
  // off: their one-off capture pays back only over long steady runs.
  static PipelineOptions fastest(Device device);

  void validate() const;  // hv::Error with the reason
};

}  // namespace hv
