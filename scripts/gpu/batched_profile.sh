#!/bin/bash
# One device call (or the second half of one, with SKIP_BUILD=1): where a large batch's GPU time goes.
# Nsight Compute's kernel times of `handview bench --batch 64 --graphs off` (cuDNN's heuristic kernels, not
# the graphs' searched ones), summed by kind of kernel for every column and batch size by
# scripts/gpu/kernel_profile.py; the CSV comes back gzipped. .carry/ as speed.sh says. Its one try so far
# (session 10, BATCH=32, after in_flight.sh and decode.sh) ran out of that call's time: give it a call of its
# own.
export HV_TARGETS="handview"
export REPORT=${REPORT:-profile}
source scripts/gpu/begin_call.sh
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -1)
timeout ${NCU_SECONDS:-240} "$NCU" --clock-control none --cache-control none --metrics gpu__time_duration.sum --csv \
  --log-file "$OUT/ncu_bench_b${BATCH:-64}.csv" $H bench --device cuda --batch ${BATCH:-64} --frames 64 --seconds 0.001 --graphs off > /dev/null 2>&1
echo "ncu exit status $?"
python3 scripts/gpu/kernel_profile.py "$OUT/ncu_bench_b${BATCH:-64}.csv"
gzip -f "$OUT/ncu_bench_b${BATCH:-64}.csv"
stamp "kernel profile"
