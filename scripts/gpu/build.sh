#!/bin/bash
# Configure and build hv_core, hv_io (no image codecs), the CLI, the core tests and the benchmarks on the
# GPU machine (PyTorch's CUDA LibTorch, no Debian packages). Expects .carry/ as docs/building.md says.
set -u
TP=$(python3 -c 'import torch;print(torch.utils.cmake_prefix_path)')
cmake -S . -B build/gpu -DCMAKE_BUILD_TYPE=Release -DHV_BUILD_APPS=OFF -DHV_WITH_OPENCV=OFF \
  -DHV_SHARED_DIR="$PWD/.carry" -DHV_GTEST_SOURCE_DIR="$PWD/.carry/googletest" \
  -DHV_BENCHMARK_ROOT="$PWD/.carry/benchmark" -DHV_CLI11_INCLUDE_DIR="$PWD/.carry/cli11" \
  -DCMAKE_PREFIX_PATH="$TP" > build-gpu-configure.log 2>&1 || { tail -30 build-gpu-configure.log; exit 1; }
# HV_TARGETS="a b" builds only those (a device call that needs three programs need not wait for all).
cmake --build build/gpu -j"$(nproc)" ${HV_TARGETS:+--target $HV_TARGETS} > build-gpu.log 2>&1 || { grep -E "error|Error" -A5 build-gpu.log | head -80; exit 1; }
