#!/usr/bin/env bash
# Installs what is missing, builds, and launches HandView Studio (arguments pass through to it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh --target handview-studio
studio=build/release/app/studio/handview-studio
args=("$@")
demo=resources/demo
if [ ${#args[@]} -eq 0 ] && [ -e "$demo" ]; then args=("$demo"); fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display; starting the studio under Xvfb (use --screenshot FILE.png to capture it)" >&2
  exec xvfb-run -a -s '-screen 0 1280x800x24' "$studio" "${args[@]}"
fi
exec "$studio" "${args[@]}"
