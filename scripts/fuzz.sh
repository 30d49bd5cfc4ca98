#!/usr/bin/env bash
# Builds the libFuzzer targets of the readers (fuzz/, clang with ASan and UBSan) in
# ${POINSOT_FUZZ_BUILD_DIR:-build/fuzz} and runs each for SECONDS (default 12: one minute for
# the five), or until POINSOT_FUZZ_RUNS inputs when that is set and comes first. The seed corpus is
# fuzz/corpus/<target> plus the bundled files of data/; what a run finds is kept in
# build/fuzz/corpus/<target> for the next run. Exits non-zero when a target crashes, leaks,
# hits a sanitizer, exceeds 2 GB or takes more than POINSOT_FUZZ_TIMEOUT seconds (default 10;
# libFuzzer's timeout is wall time, so a long run at `nice -n 19` on a busy machine wants more)
# on one input; the input that did it is left in build/fuzz/crashes/. Runs are seeded with POINSOT_FUZZ_SEED (default 1: a run is
# the start of one fixed sequence of inputs, so that CI fails on the commit that breaks a
# reader, not on a later one by chance; 0 asks libFuzzer for a random seed, for long runs).
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 600 grasp_json
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-12}"
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(grasp_json outline_dxf outline_svg mesh_assimp mesh_binary_stl)
build_dir="${POINSOT_FUZZ_BUILD_DIR:-build/fuzz}"
jobs="${POINSOT_JOBS:-$(nproc)}"

cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang -DPOINSOT_FUZZ=ON -DPOINSOT_BUILD_TESTS=OFF -DPOINSOT_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build_dir" -j "$jobs" --target $(printf 'fuzz_%s ' "${targets[@]}")

# seeds: the committed corpus and the bundled data of each reader's format
seeds_of() {
  case "$1" in
    grasp_json) find data -maxdepth 1 -name '*.json' -o -maxdepth 1 -name '*.jsonl' ;;
    outline_dxf) find data -name '*.dxf' ;;
    outline_svg) find data -name '*.svg' ;;
  esac
}
mkdir -p "$build_dir/crashes"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0"
status=0
for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target"
  mkdir -p "$corpus"
  cp -n fuzz/corpus/"$target"/* "$corpus"/ 2>/dev/null || true
  for seed in $(seeds_of "$target"); do cp -n "$seed" "$corpus/data-$(basename "$seed")"; done
  limit=(-max_total_time="$seconds" -seed="${POINSOT_FUZZ_SEED:-1}")
  [[ -z "${POINSOT_FUZZ_RUNS:-}" ]] || limit+=(-runs="$POINSOT_FUZZ_RUNS")
  log="$build_dir/$target.log"
  echo "fuzz_$target: ${limit[*]}"
  if "$build_dir/fuzz/fuzz_$target" "${limit[@]}" -timeout="${POINSOT_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build_dir/crashes/$target-" "$corpus" >"$log" 2>&1; then
    grep -E '^stat::number_of_executed_units' "$log" | sed "s/^/  /"
  else
    status=1
    echo "fuzz_$target FAILED (log $log):"
    grep -E -A30 'ERROR|==[0-9]+==|disagree|accepted' "$log" | head -60 || tail -40 "$log"
  fi
done
exit $status
