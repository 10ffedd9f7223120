#!/usr/bin/env bash
# Regenerates the bundled sample dataset resources/sample/ with the simulator.
#   packaging/make-sample.sh [RINGCAL]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
ringcal=${1:-${RINGCAL_BUILD_DIR:-$here/build}/app/ringcal}
rm -rf "$here/resources/sample"
"$ringcal" simulate "$here/resources/sample" --poses 8 --scans 5 --seed 2026
