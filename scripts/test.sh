#!/usr/bin/env bash
# Installs what is missing, builds, and runs the tests under Xvfb. --all also runs the tests labelled slow.
# --sanitize builds build/asan instead (gcc, -O1, AddressSanitizer + UBSan on every HandView target, UBSan
# fatal) and runs the same tests there; any sanitizer report, a leak included, fails its test. Leaks in
# third-party code are suppressed in tests/sanitizers/lsan.supp, each with the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
filter=(-LE slow)
sanitize=0
for arg in "$@"; do
  case "$arg" in
    --all) filter=() ;;
    --sanitize) sanitize=1 ;;
    *) echo "usage: scripts/test.sh [--all] [--sanitize]" >&2; exit 2 ;;
  esac
done
scripts/deps.sh
build=build/release
if [ $sanitize -eq 1 ]; then
  build=build/asan
  if [ ! -f $build/CMakeCache.txt ]; then
    generator=()
    command -v ninja >/dev/null && generator=(-G Ninja)
    # -O1: quicker to build than -O2 and fast enough for the suite; -g1: line numbers in the reports.
    cmake -S . -B $build "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DHV_SANITIZE=ON -DHV_BUILD_BENCH=OFF -DHV_WITH_CUDA=OFF -DHV_BUILD_TESTS=ON >/dev/null
  fi
  cmake --build $build -j "$(nproc)"
  export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
else
  scripts/build.sh
fi
export QT_QPA_PLATFORM=xcb XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
# LibTorch's OpenMP threads spin while they wait for work, taking the cores from the test's other threads
# (a GUI test draws while its analysis runs) and, under the sanitizers, slowing a test fiftyfold on a busy
# machine; waiting threads sleep instead.
export OMP_WAIT_POLICY=PASSIVE
# GUI tests need a real X server (QOpenGLWidget cannot run on the offscreen platform) with Mesa's GL.
xvfb-run -a -s '-screen 0 1280x800x24' \
  ctest --test-dir $build --output-on-failure "${filter[@]}"
