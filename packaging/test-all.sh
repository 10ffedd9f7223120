#!/usr/bin/env bash
# Second README command (and what CI runs): install the dependencies, build everything with the
# tests, and run the whole suite, GUI tests included, inside a real X server (Xvfb).
# Xvfb runs with -noreset: by default it resets whenever its last client disconnects, and a GUI test
# that connects during that reset loses its connection (SIGPIPE). With two GUI tests starting and
# ending in parallel that happened (1 in 208 tests on a CI run; 14 of 1,200 xdpyinfo connections
# from 4 parallel loops, 0 with -noreset).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/packaging/install-deps.sh"
"$here/packaging/build.sh" -DRINGCAL_BUILD_TESTS=ON -DRINGCAL_BUILD_GUI=ON -DRINGCAL_WERROR=ON
build=${RINGCAL_BUILD_DIR:-$here/build}
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure --parallel "$(nproc)"
