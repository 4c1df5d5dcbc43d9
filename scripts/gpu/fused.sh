#!/bin/bash
# One device call for fused convolutions (--fused-conv) and fp16, most telling first and every step
# time-boxed (the device budget left for it was ~7 minutes): build; the fused and fp16 CUDA tests;
# `handview bench` (random ResNet-50 weights, as the official figures) fp16 fused, then the unfused bf16
# baseline on the same card; fp16 and bf16 fused against the modules' fp32 with the trained model on the
# held-out synthetic set; `analyze` with graphs off and on. .carry/ as scripts/gpu/speed.sh says.
# Earlier calls of 2026-12-16 (docs/gpu-runs/2026-12-16-h200-fused*.txt) also ran the graph, batched and
# CUDA-against-CPU tests, and scripts/gpu/a2j_latency.py (PyTorch's own A2J-R50 latency) as a yardstick.
export HV_TARGETS="handview hv_core_pipeline_test hv_core_folded_networks_test"
source scripts/gpu/begin_call.sh
MODEL=${MODEL:-.carry/model-teacher}
HV_GOLDEN_DIR=$PWD/.carry/golden timeout 120 build/gpu/tests/core/hv_core_pipeline_test \
  --gtest_filter="${TESTS:-Pipeline.CudaFused*:Pipeline.CudaFp16*}" 2>&1 \
  | grep -E "fused|CUDA|cuDNN|fp16|OK|FAILED|PASSED|Failure|Expected|Which is|error" | head -70
timeout 30 build/gpu/tests/core/hv_core_folded_networks_test 2>&1 | tail -1
stamp "tests"
compare() { python3 scripts/gpu/compare_joints.py "$@"; }
bench() { for args in "$@"; do timeout 100 $H bench --device cuda --seconds 0.25 $args; done; }
bench "--precision fp16 --batch 64 --frames 64 --fused-conv on"
stamp "bench fused"
for sel in "uniform 25" "teacher 3"; do
  set -- $sel
  for run in "fp32 off" "fp16 on" "bf16 on"; do
    set -- $1 $2 $run
    timeout 40 $H analyze synth:1000003:${FRAMES:-1000} --model $MODEL --device cuda --selector $1 --views $2 \
      --precision $3 --fused-conv $4 --batch 64 --graphs on --out $1$2_$3_$4.json --json --quiet | grep -E '"mean_error_mm"'
    set -- $1 $2
  done
  for run in fp16_on bf16_on; do compare "$1$2 $run vs fp32_off" $1$2_fp32_off.json $1$2_$run.json; done
done
stamp "accuracy"
bench "--precision bf16 --batch 64 --frames 64 --fused-conv off"
stamp "bench baseline"
for g in off on; do
  s0=$(date +%s.%N)
  timeout 40 $H analyze synth:1000003:4000 --model $MODEL --device cuda --selector teacher --views 3 \
    --precision fp16 --fused-conv on --batch 64 --graphs $g --out graphs_$g.json --json --quiet | grep -E '"total"'
  echo "analyze 4000 frames, fp16 fused, graphs $g: $(python3 -c "import sys;print(round(float(sys.argv[2])-float(sys.argv[1]),2))" $s0 $(date +%s.%N)) s wall"
done
stamp "analyze"
