#!/bin/bash
# One device call: a batch too large for the card. The GPU test that a batch beyond any card's memory is a
# GpuMemoryError and leaves the pipeline usable; `analyze --batch 4096` (25 views: more than an 80 GB card
# holds), which must go on in halves and give the joints of a run in batches of 512; `bench` up to batch
# 128, which on an H100 used to end in LibTorch's raw out-of-memory error. .carry/ as speed.sh says.
export HV_TARGETS="handview hv_core_pipeline_test"
source scripts/gpu/begin_call.sh
timeout 60 build/gpu/tests/core/hv_core_pipeline_test --gtest_filter='Pipeline.CudaBatchBeyond*' 2>&1 \
  | grep -E "GpuMemoryError|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -20
stamp "test"
for b in 4096 512; do
  timeout 60 $H analyze synth:1000003:4096 --model .carry/model-teacher --device cuda --selector uniform --views 25 \
    --batch $b --out batch$b.json --json 2>&1 | grep -E "memory|mean_error_mm|gpu_batch|failed_frames|handview"
done
python3 scripts/gpu/compare_joints.py "batch 4096 (split) vs 512" batch512.json batch4096.json
stamp "analyze"
timeout 120 $H bench --device cuda --seconds 0.2 --batch 128 --frames 128
echo "bench exit status $?"
stamp "bench"
