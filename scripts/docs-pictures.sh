#!/usr/bin/env bash
# Regenerates the studio pictures of the README and the user guide from finished analyses of the demo:
# `handview analyze --full` over all its frames first (so that the metrics and the timeline are filled),
# then one --screenshot per picture at the studio's default window size. Look at every picture before
# committing it.
#   scripts/docs-pictures.sh [RESULTS.json]   (default: analyse the demo into a temporary file)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${HV_BUILD_DIR:-build/release}
studio=$build/app/studio/handview-studio
cli=$build/app/cli/handview
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A copy of the demo: the studio keeps its analysis cache beside the recording, which must stay clean.
cp -r resources/demo "$work/demo"
demo=$work/demo
# The user's settings, recent files and analysis caches stay out of the pictures.
export XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data XDG_CACHE_HOME=$work/cache
results=${1:-}
if [ -z "$results" ]; then
  results=$work/demo-results.json
  "$cli" analyze "$demo" --full --quiet --out "$results"
fi
shoot() {
  local out=$1; shift
  xvfb-run -a -s '-screen 0 1920x1200x24' "$studio" --screenshot "$out" --size 1280x800 \
    --results "$results" "$@" "$demo"
  echo "wrote $out"
}
shoot docs/images/studio.png --frame 41
shoot docs/images/studio-zh_CN.png --frame 41 --language zh_CN
shoot docs/images/teaching.png --frame 41 --teaching 6
# Annotating: the demo with the annotations of scripts/docs-pictures-annotations.json beside it.
cp scripts/docs-pictures-annotations.json "$work/demo.annotations.json"
shoot docs/images/annotation.png --frame 41 --raise annotation
