#!/usr/bin/env bash
# First README command: install the dependencies, build ringcal, and run it headless on the
# bundled sample dataset, writing its outputs to out/sample/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/packaging/install-deps.sh"
"$here/packaging/build.sh" -DRINGCAL_BUILD_TESTS=OFF
build=${RINGCAL_BUILD_DIR:-$here/build}
out="$here/out/sample"
mkdir -p "$out"
"$build/app/ringcal" --version
"$here/packaging/run-sample.sh" "$build/app/ringcal" "$here/resources/sample" "$out"
