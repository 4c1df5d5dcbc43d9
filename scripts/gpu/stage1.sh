#!/bin/bash
# One device call: build, stage-1 training (time-boxed) with the core tests beside it, weights back in
# 15 MiB parts (the device returns at most 16 MiB per file). Everything it prints goes to $OUT/report.txt.
set -u
exec > >(tee "$OUT/report.txt") 2>&1
T0=$(date +%s)
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
bash scripts/gpu/build.sh || exit 1
echo "build: $(( $(date +%s) - T0 )) s"
H=build/gpu/app/cli/handview
(sleep 45; HV_GOLDEN_DIR=$PWD/.carry/golden nice -n 19 ctest --test-dir build/gpu -E network_golden --output-on-failure > ctest.log 2>&1) &
$H train --stage teacher --data synth --frames ${FRAMES:-6000} --seed 0 --steps 100000 --max-time ${TRAIN_S:-330} \
  --batch ${BATCH:-16} --decay-every 250 --eval-every 250 --eval-frames 256 --checkpoint-every 100000 \
  --device cuda --out runs/teacher --name handview-synth-r18 --json 2>&1 | grep -v "ETA" | tail -40
wait
tail -25 ctest.log
cp runs/teacher/model.json runs/teacher/training_log.csv "$OUT/"
split -b 15M -d runs/teacher/teacher.safetensors "$OUT/teacher.safetensors.part"
ls -la "$OUT"
echo "total: $(( $(date +%s) - T0 )) s"
