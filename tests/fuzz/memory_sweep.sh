#!/usr/bin/env bash
# Every command under a 2 GB address space (ulimit -v 2000000) on hostile inputs under 1 MB:
# the damaged files of tests/data/bad, memory bombs made here (a billion-laughs YAML, a JSON
# nested 200,000 deep, PCD and PLY headers claiming hundreds of millions of points, a
# binary_compressed PCD lying about its size), and, where tests/fuzz/run.sh has run, up to
# PER_KIND files of each fuzz corpus. Each input is given to the commands that read its kind
# (check, detect, calibrate --intrinsics, export, evaluate, overlay); any exit but 0, 2 or 3 —
# a crash, an abort on bad_alloc, a kill, more than 20 s — is a failure.
#   tests/fuzz/memory_sweep.sh [RINGCAL (build/app/ringcal)] [PER_KIND (40)]
set -uo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
ringcal=$(realpath "${1:-$here/build/app/ringcal}")
per_kind=${2:-40}
work=$(mktemp -d /tmp/ringcal-sweep-XXXXXX)
trap 'rm -rf "$work"' EXIT
sample=$here/resources/sample

# Memory bombs, each well under 1 MB.
bombs=$work/bombs
mkdir -p "$bombs"
python3 - "$bombs" <<'PY'
import struct, sys
d = sys.argv[1]
laughs = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n'
for i in range(1, 10):
    prev = chr(ord('a') + i - 1); cur = chr(ord('a') + i)
    laughs += f'{cur}: &{cur} [' + ','.join(['*' + prev] * 9) + ']\n'
open(f'{d}/laughs.yaml', 'w').write('format: ringcal-result/1\n' + laughs + 'T_camera_lidar: *j\n')
open(f'{d}/laughs_manifest.yaml', 'w').write('format: ringcal-dataset/1\n' + laughs + 'poses: *j\n')
open(f'{d}/loop.yaml', 'w').write('format: ringcal-result/1\nloop: &x [ *x ]\nT_camera_lidar: *x\n')
open(f'{d}/deep.json', 'w').write('{"format": "ringcal-result/1", "translation": ' + '[' * 200000 + ']' * 200000 + '}')
head = 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {enc}\n'
open(f'{d}/claims_ascii.pcd', 'w').write(head.format(n=300000000, enc='ascii') + '1 2 3\n')
open(f'{d}/claims_binary.pcd', 'wb').write(head.format(n=300000000, enc='binary').encode() + b'\0' * 24)
open(f'{d}/lies_compressed.pcd', 'wb').write(head.format(n=1000, enc='binary_compressed').encode() + struct.pack('<II', 16, 0xFFFFFFF0) + b'\0' * 16)
open(f'{d}/claims.ply', 'w').write('ply\nformat ascii 1.0\nelement vertex 2147483647\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n')
open(f'{d}/big_valid.bin', 'wb').write(b''.join(struct.pack('<ffff', 5 + i % 7, i % 11, i % 3, 0.5) for i in range(60000)))
PY

# A dataset: the sample with one pose more, "x", whose image or scan is the input.
ds=$work/ds
cp -r "$sample" "$ds"
mkdir -p "$ds/x"
with_pose() {  # with_pose IMAGE SCAN: the manifest's pose x
  cp "$sample/dataset.yaml" "$ds/dataset.yaml"
  printf '  - id: "x"\n    image: %s\n    scans: [%s]\n' "$1" "$2" >>"$ds/dataset.yaml"
}

fails=0 runs=0
run() {  # run LABEL ARGS...: one command under the limits
  local code
  (ulimit -v 2000000; timeout 20 "$ringcal" "${@:2}" >"$work/out" 2>&1)
  code=$?
  runs=$((runs + 1))
  if [ $code -ne 0 ] && [ $code -ne 2 ] && [ $code -ne 3 ]; then
    fails=$((fails + 1))
    echo "FAIL (exit $code): $1: ringcal ${*:2}"
    tail -3 "$work/out" | sed 's/^/    /'
  fi
}

scan() {
  local ext=${1##*.}
  rm -f "$ds"/x/scan.*
  cp "$1" "$ds/x/scan.$ext"
  with_pose p01/image.png "x/scan.$ext"
  run "scan $1" check "$ds"
  run "scan $1" detect "$ds" -o "$work/d.json"
}
image() {
  local ext=${1##*.}
  rm -f "$ds"/x/image.*
  cp "$1" "$ds/x/image.$ext"
  with_pose "x/image.$ext" p01/scan_000.pcd
  run "image $1" detect "$ds" -o "$work/d.json"
}
manifest() {
  rm -rf "$work/m" && mkdir "$work/m" && cp "$1" "$work/m/dataset.yaml"
  run "manifest $1" check "$work/m"
  run "manifest $1" calibrate "$work/m" -o "$work/r.json"
}
intrinsics() {
  run "intrinsics $1" calibrate "$sample" --intrinsics "$1" -o "$work/r.json"
}
result() {  # result FILE [EXT]: EXT by the file's own name when not given
  local ext=${2:-${1##*.}}
  [ "$ext" = yml ] && ext=yaml
  cp "$1" "$work/result.$ext"
  run "result $1" export "$work/result.$ext" --print kitti
  run "result $1" evaluate "$work/result.$ext" "$sample/ground_truth.json"
  run "result $1" overlay "$sample" "$work/result.$ext" -o "$work/ov"
}

small() { find "$@" -type f -size -1024k 2>/dev/null; }
for f in $(small "$here"/tests/data/bad/scans "$bombs" -name '*.pcd' -o -name '*.ply' -o -name '*.bin'); do scan "$f"; done
for f in $(small "$here"/tests/data/bad/images "$here"/tests/fuzz/seeds/image); do image "$f"; done
for f in $(small "$here"/tests/data/bad/manifests -name dataset.yaml) "$bombs/laughs_manifest.yaml"; do manifest "$f"; done
for f in $(small "$here"/tests/data/bad/intrinsics) "$bombs/laughs.yaml"; do intrinsics "$f"; done
for f in $(small "$here"/tests/data/bad/results) "$bombs"/laughs.yaml "$bombs"/loop.yaml "$bombs"/deep.json; do result "$f"; done

# What the fuzzers kept: the largest PER_KIND inputs of each corpus (the fuzzers' own runs had
# the same 2 GB bound through -rss_limit_mb and -malloc_limit_mb).
corpus=$here/build-fuzz/corpus
pick() { [ -d "$corpus/$1" ] && ls -S "$corpus/$1" | head -n "$per_kind" | sed "s|^|$corpus/$1/|"; }
for f in $(pick pcd); do cp "$f" "$work/c.pcd"; scan "$work/c.pcd"; done
for f in $(pick ply); do cp "$f" "$work/c.ply"; scan "$work/c.ply"; done
for f in $(pick kitti); do cp "$f" "$work/c.bin"; scan "$work/c.bin"; done
for f in $(pick image); do cp "$f" "$work/c.png"; image "$work/c.png"; done
for f in $(pick manifest); do manifest "$f"; done
for f in $(pick intrinsics); do intrinsics "$f"; done
for f in $(pick result); do  # the first byte picked the parser: odd YAML, even JSON
  ext=json
  b=$(od -An -tu1 -N1 "$f" | tr -d ' ')
  [ -n "$b" ] && [ $((b % 2)) -eq 1 ] && ext=yaml
  tail -c +2 "$f" >"$work/c.result"
  result "$work/c.result" $ext
done

echo "$runs runs under a 2 GB address space, $fails failed"
[ $fails -eq 0 ]
