#!/usr/bin/env bash
# Installs every build and test dependency of poinsot from Debian 12 packages (run as root or
# with sudo). Nothing else is downloaded: CMake finds these packages, the build fetches nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev
  libglpk-dev libqhull-dev libtbb-dev libembree-dev libassimp-dev assimp-testmodels libfcl-dev
  libdxflib-dev libtinyxml2-dev nlohmann-json3-dev libsimdjson-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium libjs-three  # the --html viewer: three.js embedded at build time, Chromium for its browser test
  pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed python3-matplotlib  # the Python module, its tests, poinsot.label on Dask, examples/ (issue 14)
  clang libclang-rt-14-dev  # libFuzzer, ASan and UBSan for the reader fuzz targets (scripts/fuzz.sh)
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ "${#missing[@]}" -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
