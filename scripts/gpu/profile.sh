#!/bin/bash
# One device call: build; the folded networks' tests (our stem max pool kernel against LibTorch's) and every
# CUDA test of the pipeline; `handview bench` with the defaults; fp16 fused against fp32 modules with the
# trained model; Nsight Compute's kernel times of batch-1 frames (scripts/gpu/kernel_profile.py; the CSV
# comes back gzipped). .carry/ as scripts/gpu/speed.sh says. The calls of 2026-12-16 that ran it (with
# switches of that experiment, since removed) are in docs/gpu-runs/2026-12-16-h*-{profile,stem-and-bias}.txt.
export HV_TARGETS="handview hv_core_pipeline_test hv_core_folded_networks_test"
source scripts/gpu/begin_call.sh
MODEL=.carry/model-teacher
timeout 60 build/gpu/tests/core/hv_core_folded_networks_test 2>&1 | grep -E "OK|FAILED|PASSED|Failure|Expected|Which is|error|Trace" | head -30
HV_GOLDEN_DIR=$PWD/.carry/golden timeout 200 build/gpu/tests/core/hv_core_pipeline_test \
  --gtest_filter="${TESTS:-Pipeline.Cuda*}" 2>&1 \
  | grep -E "fused|CUDA|cuDNN|fp16|GpuMemory|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -60
stamp "tests"
timeout 150 $H bench --device cuda --seconds 0.25 --batch 64 --frames 64
stamp "bench"
compare() { python3 scripts/gpu/compare_joints.py "$@"; }
analyze() { timeout 40 $H analyze synth:1000003:1000 --model $MODEL --device cuda --batch 64 --graphs on --json --quiet "$@" | grep -E '"mean_error_mm"'; }
for sel in "uniform 25" "teacher 3"; do
  set -- $sel
  analyze --selector $1 --views $2 --precision fp32 --fused-conv off --out $1$2_fp32.json
  analyze --selector $1 --views $2 --precision fp16 --fused-conv on --out $1$2_fp16.json
  compare "$1$2 fp16 fused vs fp32 modules" $1$2_fp32.json $1$2_fp16.json
done
stamp "accuracy"
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -1)
timeout 100 "$NCU" --clock-control none --cache-control none --metrics gpu__time_duration.sum --csv \
  --log-file "$OUT/ncu_bench_b1.csv" $H bench --device cuda --batch 1 --frames 1 --seconds 0.001 --graphs off > /dev/null 2>&1
python3 scripts/gpu/kernel_profile.py "$OUT/ncu_bench_b1.csv"
gzip -f "$OUT/ncu_bench_b1.csv"
stamp "kernel profile"
