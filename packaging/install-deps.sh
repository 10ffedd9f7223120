#!/usr/bin/env bash
# Installs every Debian 12 package ringcal needs to build, run and test.
# Idempotent: packages already present are left as they are. Run as root (or with sudo).
#   packaging/install-deps.sh          build + run + test dependencies
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config clang-format
  # the Debian package (packaging/make-deb.sh): CPack's dependency scan and its check
  dpkg-dev file desktop-file-utils shared-mime-info
  # core libraries
  libeigen3-dev libceres-dev libopencv-dev libpcl-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  # PNG and JPEG read and written directly (core/io/png_jpeg.h), not through OpenCV's codecs
  libpng-dev libjpeg-dev
  # Debian's VTK 9 CMake config needs the MPI C headers
  libopenmpi-dev
  # GUI
  qtbase5-dev libqt5opengl5-dev libvtk9-dev libvtk9-qt-dev
  # tests: GoogleTest, Google Benchmark, a real X server and Mesa for GUI tests,
  # PCL's command-line tools and OpenCV's sample images
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri mesa-utils
  pcl-tools opencv-doc
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
