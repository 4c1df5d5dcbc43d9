#!/usr/bin/env bash
# Installs what is missing, builds, and runs the tests under Xvfb. --all also runs the tests labelled slow.
set -euo pipefail
cd "$(dirname "$0")/.."
filter=(-LE slow)
for arg in "$@"; do
  case "$arg" in
    --all) filter=() ;;
    *) echo "usage: scripts/test.sh [--all]" >&2; exit 2 ;;
  esac
done
scripts/deps.sh
scripts/build.sh
export QT_QPA_PLATFORM=xcb XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
# GUI tests need a real X server (QOpenGLWidget cannot run on the offscreen platform) with Mesa's GL.
xvfb-run -a -s '-screen 0 1280x800x24' \
  ctest --test-dir build/release --output-on-failure "${filter[@]}"
