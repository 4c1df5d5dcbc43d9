#!/bin/bash
# One device call, everything the GPU is needed for: build; the core tests (in the background); stage 1
# (A2J + teacher) and stage 2 (student), each time-boxed; the held-out table; the benchmark. The bundle
# comes back gzip'ed in 15 MiB parts (at most 8 files of 16 MiB, 64 MiB in all, return from a call).
set -u
exec > >(tee "$OUT/report.txt") 2>&1
T0=$(date +%s)
stamp() { echo "== $1 at $(( $(date +%s) - T0 )) s"; }
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
bash scripts/gpu/build.sh || exit 1
stamp "built"
H=build/gpu/app/cli/handview
(sleep 40; HV_GOLDEN_DIR=$PWD/.carry/golden nice -n 19 ctest --test-dir build/gpu -E network_golden --output-on-failure > ctest.log 2>&1) &
$H train --stage teacher --data synth --frames ${FRAMES:-6000} --seed 0 --steps 100000 --max-time ${TEACHER_S:-230} \
  --batch ${BATCH:-16} --decay-every 250 --eval-every 250 --eval-frames 256 --checkpoint-every 100000 \
  --device cuda --out runs/teacher --name handview-synth-r18 --json 2>&1 | grep -v "ETA"
stamp "teacher trained"
$H train --stage student --model runs/teacher --data synth --frames ${FRAMES:-6000} --seed 0 --steps 100000 \
  --max-time ${STUDENT_S:-60} --batch 32 --decay-every 250 --eval-every 250 --eval-frames 256 --checkpoint-every 100000 \
  --device cuda --out runs/bundle --name handview-synth-r18 --json 2>&1 | grep -v "ETA"
stamp "student trained"
$H analyze synth:1000003:2000 --model runs/bundle --device cuda --table --json --quiet
stamp "table"
$H bench --device cuda --precision bf16 --batch 32 --seconds 0.5 --frames 32
stamp "bench"
wait
grep -E "tests passed|Failed|Passed|batched vs|CUDA vs|bf16" ctest.log | head -40
tail -5 ctest.log
cp runs/teacher/training_log.csv "$OUT/teacher_log.csv"
cat runs/bundle/training_log.csv >> "$OUT/teacher_log.csv"
tar -C runs/bundle -cf - model.json teacher.safetensors student.safetensors | gzip -1 | split -b 15M -d - "$OUT/bundle.tar.gz.part"
ls -la "$OUT"
stamp "done"
