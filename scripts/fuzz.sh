#!/usr/bin/env bash
# Builds the libFuzzer targets (build/fuzz, clang, every library with ASan + UBSan + coverage) and runs
# each for MINUTES (default 10) on a scratch corpus grown from its seeds in tests/fuzz/corpus/<target>.
#   scripts/fuzz.sh [MINUTES] [TARGET...]      e.g. scripts/fuzz.sh 0.5 (a smoke run), scripts/fuzz.sh 10 nyu
# Findings (crashes, sanitizer reports, leaks, timeouts, out-of-memory) go to build/fuzz/findings/<target>/,
# each target's log to build/fuzz/logs/<target>.log; the scratch corpora stay in build/fuzz/corpus/ for
# the next run. HV_FUZZ_JOBS (default 2) targets run at once, under nice 19. Exits 1 when anything was found.
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=10
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+([.][0-9]+)?$ ]]; then
  minutes=$1
  shift
fi
all=(json manifest labels uvd annotations safetensors modeljson results analysis nyu msra hands2019 depthpng
  realsensebag azurekinect)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [ -d "tests/fuzz/corpus/$t" ] || { echo "fuzz: unknown target '$t' (targets: ${all[*]})" >&2; exit 2; }
done
jobs=${HV_FUZZ_JOBS:-2}
seconds=$(awk -v m="$minutes" 'BEGIN { s = int(m * 60 + 0.5); print (s < 1 ? 1 : s) }')

build=build/fuzz
if [ ! -f $build/CMakeCache.txt ]; then
  CC=clang CXX=clang++ cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHV_FUZZ=ON \
    -DHV_BUILD_APPS=OFF -DHV_BUILD_TESTS=OFF -DHV_BUILD_BENCH=OFF -DHV_WITH_CUDA=OFF >/dev/null
fi
nice -n 10 ninja -C $build -j "${HV_FUZZ_BUILD_JOBS:-2}" "${targets[@]/#/hv_fuzz_}"

# halt_on_error: a UBSan report is a finding, not a warning; HDF5's advisory locks fail on some file
# systems and are pointless on a private file.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export HDF5_USE_FILE_LOCKING=FALSE
mkdir -p $build/logs

run_target() {
  local t=$1 corpus=$build/corpus/$1 findings=$build/findings/$1 log=$build/logs/$1.log
  mkdir -p "$corpus" "$findings"
  cp -n tests/fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  rm -f "$corpus"/README*
  : >"$log"
  # libFuzzer stops at a finding (saved under findings/): start it again for the time left, so that one
  # shallow bug does not end the run. -rss_limit_mb also caps single allocations (malloc_limit_mb).
  local start=$SECONDS end=$((SECONDS + seconds)) runs=0 tmp
  tmp=$(mktemp -d)
  while [ $SECONDS -lt $end ] && [ $runs -lt 50 ]; do
    runs=$((runs + 1))
    (cd "$findings" && TMPDIR="$tmp" nice -n 19 "$OLDPWD/$build/tests/fuzz/hv_fuzz_$t" \
      -max_total_time=$((end - SECONDS)) -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
      -artifact_prefix="$OLDPWD/$findings/" "$OLDPWD/$corpus") >>"$log" 2>&1 || true
  done
  rm -rf "$tmp"
  echo "$((SECONDS - start)) $runs" >"$build/logs/$t.time"
}

for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  echo "fuzz: $t for ${seconds} s" >&2
  run_target "$t" &
done
wait

found=0
printf '%-12s %8s %5s %12s %8s %10s %9s\n' target seconds runs executions corpus "bytes" findings
for t in "${targets[@]}"; do
  log=$build/logs/$t.log
  execs=$(awk '/stat::number_of_executed_units/ { n += $NF } END { print n + 0 }' "$log")
  read -r secs runs <"$build/logs/$t.time"
  files=$(find "$build/corpus/$t" -type f | wc -l)
  bytes=$(du -sb "$build/corpus/$t" | cut -f1)
  n=$(find "$build/findings/$t" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
    -o -name 'oom-*' \) | wc -l)
  found=$((found + n))
  printf '%-12s %8s %5s %12s %8s %10s %9s\n' "$t" "$secs" "$runs" "$execs" "$files" "$bytes" "$n"
done
[ $found -eq 0 ] || { echo "fuzz: $found finding(s) under $build/findings/ (logs in $build/logs/)" >&2; exit 1; }
