#!/usr/bin/env bash
# Configures and builds poinsot (Release) in ${POINSOT_BUILD_DIR:-build/release}.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${POINSOT_BUILD_DIR:-build/release}"
jobs="${POINSOT_JOBS:-$(nproc)}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j "$jobs"
