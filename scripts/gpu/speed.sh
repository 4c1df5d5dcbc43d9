#!/bin/bash
# One device call for the fast CUDA path (issue 9): build; the CUDA pipeline tests; `handview bench` with
# its defaults (CUDA graphs and channels-last on; since fused.sh, fused convolutions too) and eagerly, bf16
# and fp32 (random ResNet-50 weights, as the official figures); the accuracy cost of bf16 with the trained
# model on the held-out synthetic set; `analyze` with graphs on and off. scripts/gpu/fused.sh is the later
# call for fused convolutions and fp16.
# MODEL=DIR names a bundle (default .carry/model-teacher: the shipped A2J + teacher without the student,
# which does not fit in the same call); every step is time-boxed so that the report comes back.
# .carry/ (git-ignored, carried with the call; the tree without models/*/*.safetensors plus this is ~61 MB):
#   googletest/ (Debian's /usr/src/googletest), cli11/CLI/ (/usr/include/CLI), benchmark/{include,lib}/
#   (Debian's libbenchmark headers and .so), golden/{render,a2j_decode}/ (from ../shared/data/golden),
#   model-teacher/ (the shipped teacher.safetensors and a model.json without its "student" network).
export HV_TARGETS="handview hv_core_pipeline_test"
source scripts/gpu/begin_call.sh
MODEL=${MODEL:-.carry/model-teacher}
HV_GOLDEN_DIR=$PWD/.carry/golden timeout 150 build/gpu/tests/core/hv_core_pipeline_test --gtest_filter="Pipeline.CudaGraph*:Pipeline.Batched*" 2>&1 \
  | grep -E "CUDA|batched|bf16|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -60
stamp "tests"
compare() { python3 scripts/gpu/compare_joints.py "$@"; }
bench() { for args in "$@"; do timeout 200 $H bench --device cuda --seconds 0.3 $args; done; }
# Most telling first (a call cut short still reports them): the defaults (graphs and channels-last on)
# up to batch 128, then eager with the same precision, on the same machine.
bench "--precision bf16 --batch 128 --frames 128"
bench "--precision bf16 --batch 8 --frames 64 --graphs off --channels-last off" "--precision fp32 --batch 8 --frames 64" \
      "--precision fp32 --batch 8 --frames 64 --graphs off --channels-last off"
stamp "bench"
# bf16 against fp32 with trained weights: the same frames, the same crops, only the precision differs.
for sel in "uniform 25" "teacher 3" ${EXTRA_SELECTORS:-}; do
  set -- $sel
  for p in fp32 bf16; do
    timeout 120 $H analyze synth:1000003:${FRAMES:-1000} --model $MODEL --device cuda --selector $1 --views $2 \
      --precision $p --batch 64 --out $1$2_$p.json --json --quiet | grep -E '"mean_error_mm"|"gpu_batch"|"total"'
  done
  compare "$1$2 bf16 vs fp32" $1$2_fp32.json $1$2_bf16.json
done
stamp "accuracy"
HV_GOLDEN_DIR=$PWD/.carry/golden timeout 150 build/gpu/tests/core/hv_core_pipeline_test --gtest_filter="Pipeline.CudaAgrees*" 2>&1 \
  | grep -E "CUDA|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -30
# analyze with and without graphs and channels-last (the last batch of 1000 frames, 40, replays the
# 64-frame graph padded): joints against eager bf16, and the wall time, on 1000 and 4000 frames.
for frames in 1000 4000; do
  for g in off on; do
    s0=$(date +%s.%N)
    timeout 150 $H analyze synth:1000003:$frames --model $MODEL --device cuda --selector teacher --views 3 \
      --precision bf16 --batch 64 --graphs $g --channels-last $g --out graphs_$g.json --json --quiet | grep -E '"gpu_batch"|"total"'
    echo "analyze $frames frames, graphs and channels-last $g: $(python3 -c "import sys;print(round(float(sys.argv[2])-float(sys.argv[1]),2))" $s0 $(date +%s.%N)) s wall"
  done
  compare "teacher3 bf16 graphs+channels-last vs eager, $frames frames" graphs_off.json graphs_on.json
done
stamp "analyze with graphs"
