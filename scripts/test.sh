#!/usr/bin/env bash
# Builds poinsot and runs the whole GoogleTest suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir="${POINSOT_BUILD_DIR:-build/release}"
ctest --test-dir "$build_dir" --output-on-failure -j "${POINSOT_JOBS:-$(nproc)}"
