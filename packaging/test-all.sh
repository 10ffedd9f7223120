#!/usr/bin/env bash
# Second README command (and what CI runs): install the dependencies, build everything with the
# tests, and run the whole suite, GUI tests included, inside a real X server (Xvfb).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/packaging/install-deps.sh"
"$here/packaging/build.sh" -DRINGCAL_BUILD_TESTS=ON -DRINGCAL_BUILD_GUI=ON -DRINGCAL_WERROR=ON
build=${RINGCAL_BUILD_DIR:-$here/build}
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --parallel "$(nproc)"
