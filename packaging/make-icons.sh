#!/usr/bin/env bash
# Renders the application icon resources/icons/ringcal.svg to the PNG sizes the workbench's window
# and the desktop's icon theme use (needs rsvg-convert: apt-get install librsvg2-bin).
#   packaging/make-icons.sh
set -euo pipefail
icons=$(cd "$(dirname "$0")/../resources/icons" && pwd)
for size in 32 64 256; do
  rsvg-convert -w "$size" -h "$size" "$icons/ringcal.svg" -o "$icons/ringcal-$size.png"
done
