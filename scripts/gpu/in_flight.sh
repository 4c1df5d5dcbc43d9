#!/bin/bash
# One device call: batches in flight. Build; the GPU test that batches on three lanes give each batch's own
# estimates; `handview bench` with 1, 2 and 3 batches in flight up to batch 8 (BATCH sets it).
# .carry/ as speed.sh says.
export HV_TARGETS="handview hv_core_pipeline_test"
source scripts/gpu/begin_call.sh
HV_GOLDEN_DIR=$PWD/.carry/golden timeout 100 build/gpu/tests/core/hv_core_pipeline_test \
  --gtest_filter="${TESTS:-Pipeline.CudaBatchesInFlight*:Pipeline.Started*}" 2>&1 \
  | grep -E "in flight|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -40
stamp "tests"
for k in ${IN_FLIGHT:-1 2 3}; do
  timeout 80 $H bench --device cuda --seconds 0.2 --batch ${BATCH:-8} --frames 64 --in-flight $k 2>&1
done
stamp "bench"
