#!/usr/bin/env bash
# Installs every Debian 12 package slosh needs to build, test and plot, and clang with its libFuzzer
# runtime (libclang-rt-14-dev) for the fuzz targets (fuzz/, -DSLOSH_FUZZ=ON). Safe to run again.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  libtbb-dev libeigen3-dev libfftw3-dev libgsl-dev
  libcli11-dev libfmt-dev doctest-dev libtomlplusplus-dev nlohmann-json3-dev
  gnuplot-nox
  libopenmpi-dev openmpi-bin
  clang libclang-rt-14-dev
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
