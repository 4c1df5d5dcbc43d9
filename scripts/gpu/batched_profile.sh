#!/bin/bash
# One device call (or the second half of one, with SKIP_BUILD=1): where a large batch's GPU time goes.
# Nsight Compute's kernel times of `handview bench --columns UNIFORM-25 --batch 64 --graphs off` (cuDNN's
# heuristic kernels, not the graphs' searched ones), summed by kind of kernel for every batch size by
# scripts/gpu/kernel_profile.py; the CSV comes back gzipped. Then scripts/gpu/frame_parts.py (candidate
# speed-ups timed alone). .carry/ as speed.sh says. Session 10's try of all six columns under ncu ran out of
# its call's time; one column is about a sixth of the kernels.
export HV_TARGETS="handview"
export REPORT=${REPORT:-profile}
source scripts/gpu/begin_call.sh
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -1)
CSV="$OUT/ncu_bench_${COLUMN:-UNIFORM-25}_b${BATCH:-64}.csv"
timeout ${NCU_SECONDS:-200} "$NCU" --clock-control none --cache-control none --metrics gpu__time_duration.sum --csv \
  --log-file "$CSV" $H bench --device cuda --batch ${BATCH:-64} --frames 64 --seconds 0.001 --graphs off \
  --columns ${COLUMN:-UNIFORM-25} > /dev/null 2>&1
echo "ncu exit status $?"
python3 scripts/gpu/kernel_profile.py "$CSV"
gzip -f "$CSV"
stamp "kernel profile"
timeout ${PARTS_SECONDS:-150} python3 scripts/gpu/frame_parts.py
stamp "frame parts"
