#!/bin/bash
# One device call (or, with SKIP_BUILD=1, after in_flight.sh): our CUDA decoding of A2J's heads
# (core/cuda/AnchorDecodeCuda.cu). Its test against LibTorch's decoding; `handview bench` up to batch 32
# (BATCH), one and three batches in flight; fp16 fused against fp32 modules with the trained model (the
# accuracy bound). Session 10's call also ran the bench and the accuracy with LibTorch's decoding, through a
# switch of that experiment since removed: docs/gpu-runs/2026-12-16-h200-anchor-decode.txt. .carry/ as
# speed.sh says.
export HV_TARGETS="handview hv_core_folded_networks_test"
export REPORT=${REPORT:-decode}
source scripts/gpu/begin_call.sh
timeout 60 build/gpu/tests/core/hv_core_folded_networks_test 2>&1 \
  | grep -E "OK|FAILED|PASSED|Failure|Expected|Which is|error|trace" | head -40
stamp "tests"
for k in 1 3; do
  timeout 80 $H bench --device cuda --seconds 0.2 --batch ${BATCH:-32} --frames 64 --in-flight $k 2>&1
done
stamp "bench"
source scripts/gpu/accuracy.sh
