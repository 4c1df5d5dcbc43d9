#!/bin/bash
# One device call, everything the GPU is needed for: build; the core tests (in the background); stage 1
# (A2J + teacher) and stage 2 (student), each time-boxed; the held-out table; the benchmark.
# Weights come back as soon as each stage ends (gzip'ed, 15 MiB parts: a call returns at most 8 files of
# 16 MiB, 64 MiB in all), so a call cut short still returns what it finished. Every stage has a timeout
# that keeps the whole script inside ${CALL_S:-560} s.
set -u
exec > >(tee "$OUT/report.txt") 2>&1
T0=$(date +%s)
stamp() { echo "== $1 at $(( $(date +%s) - T0 )) s"; }
left() { echo $(( ${CALL_S:-560} - ($(date +%s) - T0) - ${1:-0} )); }
bounded() {  # bounded RESERVE COMMAND...: run it if more than RESERVE + 10 s are left, killed RESERVE s before the end
  local t; t=$(left "$1"); shift
  if [ "$t" -gt 10 ]; then timeout "$t" "$@"; else echo "skipped (no time left): $*"; fi
}
pack() {  # pack NAME DIR FILES...: a gzip'ed tar in 15 MiB parts under $OUT
  local name=$1 dir=$2; shift 2
  tar -C "$dir" -cf - "$@" | gzip -1 | split -b 15M -d - "$OUT/$name.tar.gz.part"
}
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
[ -n "${SKIP_BUILD:-}" ] || bash scripts/gpu/build.sh || exit 1
stamp "built"
H=${HANDVIEW:-build/gpu/app/cli/handview}
DEVICE=${DEVICE:-cuda}  # DEVICE=cpu BACKBONE=resnet18-tiny SKIP_BUILD=1 ...: a dry run of this script anywhere
(sleep 30; HV_GOLDEN_DIR=$PWD/.carry/golden timeout 240 nice -n 19 ctest --test-dir build/gpu -E network_golden \
   --output-on-failure > ctest.log 2>&1; grep -E "tests passed|Failed|\(Failed\)|batched vs|CUDA vs|bf16" ctest.log | head -40) &
TESTS=$!  # waited for by its pid: a bare `wait` would also wait for the tee behind `exec >`, forever
timeout $(( ${TEACHER_S:-200} + 120 )) $H train --stage teacher --data synth --frames ${FRAMES:-6000} --seed 0 \
  --steps 100000 --max-time ${TEACHER_S:-200} --batch ${BATCH:-16} --decay-every 250 --eval-every 250 --eval-frames 256 \
  --checkpoint-every 100000 --backbone ${BACKBONE:-resnet18} --device $DEVICE --out runs/teacher --name handview-synth-r18 --json 2>&1 | grep -v "ETA"
stamp "teacher trained"
cp runs/teacher/training_log.csv "$OUT/teacher_log.csv"
pack teacher runs/teacher model.json teacher.safetensors
stamp "teacher packed"
timeout $(( ${STUDENT_S:-45} + 90 )) $H train --stage student --model runs/teacher --data synth --frames ${FRAMES:-6000} \
  --seed 0 --steps 100000 --max-time ${STUDENT_S:-45} --batch 32 --decay-every 250 --eval-every 250 --eval-frames 256 \
  --checkpoint-every 100000 --device $DEVICE --out runs/bundle --name handview-synth-r18 --json 2>&1 | grep -v "ETA"
stamp "student trained"
[ -f runs/bundle/student.safetensors ] && pack student runs/bundle model.json student.safetensors
bounded 60 $H analyze synth:1000003:${TABLE_FRAMES:-2000} --model runs/bundle --device $DEVICE --table --json --quiet
stamp "table"
bounded 20 $H bench --device $DEVICE --precision bf16 --batch 32 --seconds 0.3 --frames 32
stamp "bench"
wait $TESTS
ls -la "$OUT"
stamp "done"
