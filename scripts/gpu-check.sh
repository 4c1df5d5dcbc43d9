#!/usr/bin/env bash
# The GPU check, for a machine with an NVIDIA GPU, the CUDA toolkit (nvcc) and PyTorch with CUDA:
#   1. configures the `gpu` preset (hv_core, the CLI, the tests, the benchmarks; no Qt, VTK or OpenCV)
#      against PyTorch's LibTorch and builds it into build/gpu;
#   2. runs the tests, the CUDA ones included (CUDA renderer = CPU renderer, batched CUDA path = eager
#      CPU path, CUDA graphs, several batches in flight);
#   3. `handview bench --device cuda`: frames per second of the paper's columns at batch 1, 8, ... 32;
#   4. the accuracy check: the bundled model on 1000 held-out synthetic frames, the default CUDA path
#      (fp16, fused convolutions, graphs) against fp32 with the networks' own layers, for UNIFORM-25 and
#      SELECT-3; fails when a frame's joints move by more than 0.05 mm on average;
#   5. with --table, the bundled model's UNIFORM/SELECT/LIGHT table on 2000 held-out frames in fp32,
#      to compare with models/handview-synth-r18/MODEL_CARD.md.
# Usage: scripts/gpu-check.sh [--table] [--out DIR] [-- CMAKE_ARGS...]
# The report goes to stdout and DIR/report.txt (default build/gpu-check). Where Debian's packages are not
# installed, pass GoogleTest, Google Benchmark, CLI11 and nlohmann-json to CMake (docs/building.md), e.g.
#   scripts/gpu-check.sh -- -DHV_GTEST_SOURCE_DIR=/usr/src/googletest -DHV_CLI11_INCLUDE_DIR=$HOME/cli11 \
#     -DHV_NLOHMANN_JSON_INCLUDE_DIR=$HOME/nlohmann-json
# docs/performance.md says which figures this reproduces.
set -euo pipefail
cd "$(dirname "$0")/.."
table=0
out=build/gpu-check
cmake_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --table) table=1 ;;
    --out) out=$2; shift ;;
    --) shift; cmake_args=("$@"); break ;;
    *) echo "usage: scripts/gpu-check.sh [--table] [--out DIR] [-- CMAKE_ARGS...]" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$out"
exec > >(tee "$out/report.txt") 2>&1
t0=$(date +%s)
stamp() { echo "== $1 ($(( $(date +%s) - t0 )) s)"; }

python=${HV_PYTHON:-python3}
prefix=$("$python" -c 'import torch; print(torch.utils.cmake_prefix_path)') ||
  { echo "gpu-check: $python cannot import torch (set HV_PYTHON to a python3 with PyTorch)"; exit 1; }
"$python" -c 'import torch; assert torch.cuda.is_available()' ||
  { echo "gpu-check: PyTorch sees no CUDA device"; exit 1; }
command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
echo "PyTorch $("$python" -c 'import torch; print(torch.__version__)'), $(date -u '+%Y-%m-%d %H:%M UTC')"

cmake --preset gpu -DCMAKE_PREFIX_PATH="$prefix" "${cmake_args[@]}" > "$out/configure.log" ||
  { tail -30 "$out/configure.log"; exit 1; }
grep -E "HandView:" "$out/configure.log" || true
cmake --build build/gpu -j "$(nproc)" > "$out/build.log" 2>&1 || { grep -E "error" -A5 "$out/build.log" | head -60; exit 1; }
stamp "built"

ctest --test-dir build/gpu --output-on-failure > "$out/ctest.log" 2>&1 && tests=0 || tests=$?
grep -E "tests passed|\(Failed\)|\(Timeout\)|Not Run" "$out/ctest.log" || true
stamp "tests"

handview=build/gpu/app/cli/handview
"$handview" bench --device cuda --batch 32
stamp "bench (random ResNet-50 weights, as the official figures)"

# The mean distance (mm) between two runs' joints over the frames both estimated, and the worst frame.
compare() {
  "$python" - "$@" <<'EOF'
import json, math, sys
label, limit = sys.argv[1], float(sys.argv[4])
a, b = ({f["frame"]: f["xyz_mm"] for f in json.load(open(p))["frames"] if "xyz_mm" in f} for p in sys.argv[2:4])
d = [sum(math.dist(p, q) for p, q in zip(a[k], b[k])) / len(a[k]) for k in a if k in b]
print(f"{label}: mean {sum(d) / len(d):.4f} mm, worst frame {max(d):.4f} mm, {len(d)} frames")
sys.exit(0 if d and max(d) <= limit else 1)
EOF
}
accuracy=0
model=models/handview-synth-r18
for selection in "uniform 25" "teacher 3"; do
  set -- $selection
  "$handview" analyze synth:1000003:1000 --model $model --device cuda --selector "$1" --views "$2" --batch 64 \
    --precision fp32 --fused-conv off --graphs off --quiet --out "$out/$1$2-fp32.json"
  "$handview" analyze synth:1000003:1000 --model $model --device cuda --selector "$1" --views "$2" --batch 64 \
    --graphs on --quiet --out "$out/$1$2-default.json"
  compare "$1-$2, default CUDA path vs fp32" "$out/$1$2-fp32.json" "$out/$1$2-default.json" 0.05 || accuracy=1
done
stamp "accuracy"

if [ $table -eq 1 ]; then
  "$handview" analyze synth:1000003:2000 --model $model --device cuda --precision fp32 --table --quiet
  stamp "table"
fi

if [ $tests -ne 0 ] || [ $accuracy -ne 0 ]; then
  echo "gpu-check: FAILED (tests: $([ $tests -eq 0 ] && echo passed || echo "see $out/ctest.log"), accuracy: $([ $accuracy -eq 0 ] && echo within 0.05 mm || echo "over 0.05 mm"))"
  exit 1
fi
echo "gpu-check: passed"
