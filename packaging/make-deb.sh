#!/usr/bin/env bash
# Builds ringcal and packs it as a Debian package, build/packages/ringcal_VERSION_ARCH.deb: the
# workbench and the command line in /usr/bin, the sample dataset in /usr/share/ringcal/sample, the
# launcher, icon and session file type; its Depends list the Debian libraries the programs link.
# Install it with `apt-get install ./build/packages/ringcal_*.deb`.
#   packaging/make-deb.sh [extra cmake -D options...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${RINGCAL_BUILD_DIR:-$here/build}
"$here/packaging/install-deps.sh"
"$here/packaging/build.sh" "$@"
(cd "$build" && cpack -G DEB)
ls "$build"/packages/*.deb
