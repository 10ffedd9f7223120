#!/usr/bin/env bash
# Fuzzes every reader of files that come from elsewhere (tests/fuzz/fuzz_*.cpp) with clang's
# libFuzzer under AddressSanitizer and UndefinedBehaviorSanitizer, each for SECONDS, two at a time.
# Each target starts from its seed corpus (tests/fuzz/seeds, tests/data, the bundled sample) and
# keeps what it finds in build-fuzz/corpus/<target>; a crash, a sanitizer report, an input that
# takes over 20 s or a run that needs over 2 GB stops that target, its input saved as
# build-fuzz/crashes/<target>-*. Every such input becomes a fixed bug and a file in tests/data/bad.
#   tests/fuzz/run.sh [SECONDS (600)] [TARGET ...]   # after packaging/install-deps.sh, + clang
# Prints each target's executions per second, corpus size and verdict; exits 1 if any failed.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(manifest intrinsics result session pcd ply kitti image)
build=${RINGCAL_FUZZ_DIR:-$here/build-fuzz}

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
flags+=" -fno-omit-frame-pointer -DEIGEN_MALLOC_ALREADY_ALIGNED=1"  # as packaging/sanitize.sh
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DRINGCAL_BUILD_GUI=OFF -DRINGCAL_BUILD_TESTS=OFF -DRINGCAL_BUILD_BENCHMARKS=OFF \
  -DRINGCAL_BUILD_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target "${targets[@]/#/fuzz_}"

# Seeds: what each reader is given in real use and the damaged files the tests already hold.
seed_dirs() {
  local d=$here/tests/data s=$here/resources/sample f=$here/tests/fuzz/seeds
  case $1 in
    manifest) echo "$s/dataset.yaml $d/acfr-vlp16/dataset.yaml $d/bad/manifests/*/dataset.yaml" ;;
    intrinsics) echo "$s/camera.yaml $d/acfr-vlp16/camera_info.yaml $d/bad/intrinsics" ;;
    result) echo "$f/result" ;;  # the first byte picks JSON or YAML
    session) echo "$f/session" ;;
    pcd) echo "$s/p01/scan_000.pcd $d/bad/scans/*.pcd" ;;
    ply) echo "$f/ply $d/bad/scans/*.ply" ;;
    kitti) echo "$f/kitti $d/bad/scans/*.bin" ;;
    image) echo "$f/image $d/bad/images" ;;
  esac
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/packaging/lsan.supp:print_suppressions=0"
mkdir -p "$build/crashes" "$build/logs"
run_one() {
  local t=$1 corpus=$build/corpus/$1 seeds=$build/seeds/$1
  mkdir -p "$corpus" "$seeds"
  # libFuzzer takes folders of seeds: single seed files are copied into one.
  for p in $(seed_dirs "$t"); do
    if [ -d "$p" ]; then cp -r "$p"/. "$seeds"/; elif [ -f "$p" ]; then
      cp "$p" "$seeds/$(echo "$p" | md5sum | cut -c1-8)-$(basename "$p")"; fi
  done
  if [ "$t" = result ]; then  # the tests' damaged results, behind the byte that picks the parser
    for r in "$here"/tests/data/bad/results/*; do
      case $r in *.json) b=0 ;; *) b=1 ;; esac
      { printf '%s' "$b"; cat "$r"; } >"$seeds/bad-$(basename "$r")"
    done
  fi
  # -timeout 20 s: the issue's bound on any one input; -rss_limit_mb/-malloc_limit_mb 2048: the
  # memory a run may take (a 2 GB address space); -max_len 64 KiB keeps the runs fast while
  # reaching every header field.
  "$build/tests/fuzz/fuzz_$t" "$corpus" "$seeds" -max_total_time="$seconds" -timeout=20 \
    -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$build/crashes/$t-" >"$build/logs/$t.log" 2>&1
}

status=0
jobs=${RINGCAL_FUZZ_JOBS:-$(nproc)}
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  pids=()
  for t in "${targets[@]:i:jobs}"; do
    run_one "$t" &
    pids+=("$!:$t")
  done
  for p in "${pids[@]}"; do
    t=${p#*:}
    if wait "${p%%:*}"; then verdict=clean; else verdict="FAILED (build-fuzz/logs/$t.log)"; status=1; fi
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/logs/$t.log" | grep -o '[0-9]*$' || true)
    speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$build/logs/$t.log" | grep -o '[0-9]*$' || true)
    files=$(find "$build/corpus/$t" -type f | wc -l)
    printf '%-11s %s runs, %s exec/s, corpus %s files (%s) — %s\n' "$t" "${runs:-?}" \
      "${speed:-?}" "$files" "$(du -sh "$build/corpus/$t" | cut -f1)" "$verdict"
  done
done
exit $status
