#!/usr/bin/env bash
# Configures and builds the release preset (used by run.sh and test.sh); extra arguments go to cmake --build.
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f build/release/CMakeCache.txt ]; then
  cmake --preset release "${generator[@]}" >/dev/null
fi
cmake --build build/release -j "$(nproc)" "$@"
