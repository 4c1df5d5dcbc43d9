#!/usr/bin/env bash
# Renders the icon's PNG sizes (committed; `cmake --install` puts them in share/icons/hicolor) from
# resources/icons/org.handview.HandView.svg. Needs rsvg-convert (Debian: librsvg2-bin); run after changing the SVG.
set -euo pipefail
cd "$(dirname "$0")/../resources/icons"
for size in 16 22 24 32 48 64 128 256; do
  mkdir -p "hicolor/${size}x${size}/apps"
  rsvg-convert -w "$size" -h "$size" org.handview.HandView.svg -o "hicolor/${size}x${size}/apps/org.handview.HandView.png"
done
