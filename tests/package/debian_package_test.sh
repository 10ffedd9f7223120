#!/usr/bin/env bash
# The Debian package `cpack -G DEB` makes from this build (packaging/make-deb.sh) holds what a user
# installs and it works from where it lands: unpacked into a scratch root, its ringcal runs the
# README's first command on its own copy of the sample and finds the transform; with the workbench,
# its launcher validates, its icons are in the theme and its ringcal-gui opens the installed sample
# and calibrates it (needs an X display, as the ui/ tests do). Its Depends are the Debian packages
# of the libraries the programs link, so apt installs it with nothing else on this machine.
#   debian_package_test.sh BUILD_DIR GUI(ON|OFF) SOURCE_DIR
set -euo pipefail
build=$1 gui=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/staging" \
  -D CPACK_OUTPUT_FILE_PREFIX="$work/out" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack could not make the package"; }
debs=("$work"/out/*.deb)
{ [ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ]; } || fail "expected one .deb in $work/out"
deb=${debs[0]}
echo "package: $(basename "$deb"), $(du -h "$deb" | cut -f1)"
[ "$(dpkg-deb -f "$deb" Package)" = ringcal ] || fail "package name is not ringcal"

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# The CLI links these (Ceres statically, so glog beneath it).
for lib in libopencv-imgproc libpcl-io libyaml-cpp libgoogle-glog; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib"
done
if [ "$gui" = ON ]; then
  for lib in libqt5widgets5 libvtk9; do
    grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib (the workbench links it)"
  done
fi
# apt would install it here with nothing more: every dependency is a package the build has.
apt-get install -s "$deb" >"$work/apt.log" 2>&1 || { cat "$work/apt.log"; fail "apt refuses it"; }
grep -q '^Inst ringcal ' "$work/apt.log" ||
  { cat "$work/apt.log"; fail "apt would not install it"; }
if grep '^Inst ' "$work/apt.log" | grep -qv '^Inst ringcal '; then
  cat "$work/apt.log"
  fail "apt would need more packages than the build had"
fi

root="$work/root"
dpkg-deb -x "$deb" "$root"
for f in usr/bin/ringcal usr/share/ringcal/sample/dataset.yaml usr/share/doc/ringcal/formats.md; do
  [ -e "$root/$f" ] || fail "the package lacks /$f"
done
file -b "$root/usr/bin/ringcal" | grep -q ", stripped" || fail "/usr/bin/ringcal is not stripped"

"$source/packaging/run-sample.sh" "$root/usr/bin/ringcal" "$root/usr/share/ringcal/sample" \
  "$work/sample" >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "run-sample failed"; }
translation=$(sed -n 's/^translation error: *\([0-9.]*\) mm.*/\1/p' "$work/sample/evaluation.txt")
echo "installed ringcal on the installed sample: translation error $translation mm"
awk -v t="$translation" 'BEGIN { exit !(t != "" && t < 20) }' ||
  fail "translation error '$translation' mm on the sample (expected below 20)"
[ -f "$work/sample/overlay/p01.png" ] || fail "no overlay image for p01"
# PNG and JPEG are read without OpenCV's codecs; the other formats through the plugin, which the
# installed ringcal finds beside itself (a PGM in place of the sample's first picture).
[ -e "$root/usr/lib/ringcal/ringcal_opencv_codecs.so" ] || fail "the package lacks the codec plugin"
grep -q libopencv-imgcodecs <<<"$depends" || fail "Depends lacks libopencv-imgcodecs (the plugin)"
cp -r "$root/usr/share/ringcal/sample" "$work/pgm"
{ printf 'P5\n640 480\n255\n'; head -c 307200 /dev/zero | tr '\0' '\200'; } >"$work/pgm/p01/image.pgm"
sed -i 's|p01/image.png|p01/image.pgm|' "$work/pgm/dataset.yaml"
"$root/usr/bin/ringcal" check "$work/pgm" >"$work/pgm.log" 2>&1 ||
  { cat "$work/pgm.log"; fail "the installed ringcal cannot read a PGM picture"; }

if [ "$gui" = ON ]; then
  for f in usr/bin/ringcal-gui usr/share/applications/ringcal.desktop \
    usr/share/mime/packages/ringcal.xml usr/share/icons/hicolor/scalable/apps/ringcal.svg \
    usr/share/icons/hicolor/256x256/apps/ringcal.png \
    usr/share/icons/hicolor/32x32/apps/ringcal.png; do
    [ -e "$root/$f" ] || fail "the package lacks /$f"
  done
  desktop-file-validate "$root/usr/share/applications/ringcal.desktop" ||
    fail "the launcher does not validate"
  # The session file type, as Debian's shared-mime-info trigger will compile it.
  update-mime-database "$root/usr/share/mime" >/dev/null 2>&1 ||
    fail "update-mime-database refuses the package's file type"
  grep -q '\*\.ringcal' "$root/usr/share/mime/globs2" || fail "*.ringcal is not a known file type"
  exec_line=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$root/usr/share/applications/ringcal.desktop")
  [ -x "$root/usr/bin/$exec_line" ] || fail "the launcher runs '$exec_line', not in /usr/bin"
  # The installed workbench, on the sample beside it (not the source tree's): detects, calibrates,
  # shows itself, and lists the dataset it opened among its recent ones (its own settings here).
  XDG_CONFIG_HOME="$work/config" timeout 120 "$root/usr/bin/ringcal-gui" --sample --calibrate \
    --screenshot "$work/gui.png" >"$work/gui.log" 2>&1 ||
    { cat "$work/gui.log"; fail "the installed ringcal-gui failed"; }
  [ -s "$work/gui.png" ] || fail "the installed ringcal-gui saved no picture"
  grep -qF "$(realpath "$root/usr/share/ringcal/sample")" "$work/config/ringcal/workbench.conf" ||
    fail "the installed ringcal-gui did not open the installed sample"
fi
echo "the package installs and runs"
