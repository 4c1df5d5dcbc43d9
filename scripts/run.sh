#!/usr/bin/env bash
# Installs what is missing, builds, and launches HandView Studio (arguments pass through to it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh --target handview-studio
studio=build/release/app/studio/handview-studio
args=("$@")
# The demo opens unless a recording is named: options alone (--screenshot x.png, --teaching 3) still get it.
# The options that take a value are those of app/studio/main.cpp.
demo=resources/demo
named=0
skip=0
for arg in "${args[@]}"; do
  if [ $skip -eq 1 ]; then skip=0; continue; fi
  case "$arg" in
    --screenshot | --size | --scale | --teaching | --frame | --language) skip=1 ;;
    -*) ;;
    *) named=1 ;;
  esac
done
if [ $named -eq 0 ] && [ -e "$demo" ]; then args+=("$demo"); fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display; starting the studio under Xvfb (use --screenshot FILE.png to capture it)" >&2
  exec xvfb-run -a -s '-screen 0 1280x800x24' "$studio" "${args[@]}"
fi
exec "$studio" "${args[@]}"
