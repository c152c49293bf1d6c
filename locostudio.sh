#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# LocoStudio set-up on Debian 12: installs what is missing, builds, then
#   ./locostudio.sh [ROBOT.grid]   starts the studio (default robots/snake5.grid)
#   ./locostudio.sh test           runs the whole test suite through ctest
set -euo pipefail
cd "$(dirname "$0")"

# Every Debian package the build, the studio and the tests need.
PACKAGES=(
  build-essential cmake pkg-config git
  qt6-base-dev qt6-svg-dev qt6-serialport-dev qt6-tools-dev qt6-tools-dev-tools
  qt6-l10n-tools qt6-translations-l10n qt6-qpa-plugins
  libode-dev libeigen3-dev libosmesa6-dev libqcustomplot-dev libfftw3-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpagmo-dev
  clang libclang-rt-14-dev
  xvfb xauth socat fonts-dejavu-core ffmpeg
  liburdfdom-tools libmujoco-dev libnlopt-cxx-dev libdlib-dev libboost-math-dev openmpi-bin libopenmpi-dev
  help2man desktop-file-utils appstream shared-mime-info man-db dpkg-dev
)

install_missing() {
  local missing=() pkg
  for pkg in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "locostudio.sh: installing ${missing[*]}"
  local sudo=()
  [[ $(id -u) -eq 0 ]] || sudo=(sudo)
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

build_release() {
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
  cmake --build build/release --parallel "$(nproc)"
}

install_missing
build_release
case "${1:-}" in
  test)
    export QT_QPA_PLATFORM=offscreen
    ctest --test-dir build/release --output-on-failure --parallel "$(nproc)" --timeout 600
    ;;
  -h|--help)
    sed -n '2,4p' "$0"
    ;;
  *)
    exec build/release/bin/locostudio "${1:-robots/snake5.grid}"
    ;;
esac
