#!/bin/bash
# One device call: batches in flight. Build; the GPU tests that batches on several lanes give each batch's
# own estimates; `handview bench` with 1, 2 and 3 batches in flight up to batch 8 (IN_FLIGHT and BATCH set
# them); `analyze` of synthetic frames with the trained model, one batch at a time against 3 in flight at
# batches 1 and 8 (the joints must agree; wall time and GPU time per frame). .carry/ as speed.sh says.
export HV_TARGETS="handview hv_core_pipeline_test hv_core_folded_networks_test"
source scripts/gpu/begin_call.sh
HV_GOLDEN_DIR=$PWD/.carry/golden timeout 200 build/gpu/tests/core/hv_core_pipeline_test \
  --gtest_filter="${TESTS:-Pipeline.CudaBatchesInFlight*:Pipeline.Started*}" 2>&1 \
  | grep -E "in flight|fused|fp16|GpuMemory|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -60
stamp "tests"
for k in ${IN_FLIGHT:-1 2 3}; do
  timeout 80 $H bench --device cuda --seconds 0.2 --batch ${BATCH:-8} --frames 64 --in-flight $k 2>&1
done
stamp "bench"
[ -n "${ANALYZE_FRAMES:-1000}" ] || exit 0
for sel in "uniform 25" "teacher 3"; do
  set -- $sel
  for b in 1 8; do
    for k in 1 3; do
      t0=$(date +%s%N)
      timeout 80 $H analyze synth:1000003:${ANALYZE_FRAMES:-1000} --model .carry/model-teacher --device cuda \
        --selector $1 --views $2 --batch $b --in-flight $k --graphs on --out $1$2_b${b}_k$k.json --json --quiet \
        | python3 -c 'import json, sys
d = json.load(sys.stdin)
print(sys.argv[1], "frames", d["frames"], "failed", d["failed_frames"], "mean_error_mm", round(d["mean_error_mm"], 4),
      "gpu ms a frame", round(d["timings_ms"]["gpu_batch"], 4), end=" ")' "$1-$2 batch $b, $k in flight:"
      echo "wall $(( ($(date +%s%N) - t0) / 1000000 )) ms"
    done
    python3 scripts/gpu/compare_joints.py "$1-$2 batch $b, 3 in flight vs 1" $1$2_b${b}_k1.json $1$2_b${b}_k3.json
  done
done
stamp "analyze"
