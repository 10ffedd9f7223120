#!/usr/bin/env bash
# The core and command-line test suites under AddressSanitizer and UndefinedBehaviorSanitizer:
# a build of its own (build-sanitize/, no workbench: Qt and VTK are not ours to instrument), then
# every core/ and e2e/ test. Any report fails the run: UBSan does not recover, ASan stops at the
# first error, LeakSanitizer reports leaks at exit (third-party leaks that are not ours are listed
# in packaging/lsan.supp, each with why).
#   packaging/sanitize.sh            # after packaging/install-deps.sh; about 25 min on 2 cores
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${RINGCAL_SANITIZE_DIR:-$here/build-sanitize}
# Eigen stops trusting malloc's 16-byte alignment when it sees AddressSanitizer and then frees
# with its own scheme what the uninstrumented PCL allocated with malloc (a heap-buffer-overflow
# report in Eigen's handmade_aligned_free on the first run): our code must allocate as the
# system's libraries do. UBSan's alignment check still catches a misaligned Eigen access.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRINGCAL_BUILD_GUI=OFF -DRINGCAL_BUILD_TESTS=ON -DRINGCAL_BUILD_BENCHMARKS=OFF \
  -DRINGCAL_WERROR=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/packaging/lsan.supp:print_suppressions=0"
cd "$build"
# The Debian package test packs this build, which is not what ships: left out.
ctest --output-on-failure --parallel "$(nproc)" -R '^(core|e2e)/' -E 'Package\.'
