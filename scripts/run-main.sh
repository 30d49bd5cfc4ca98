#!/usr/bin/env bash
# The README's main job: build poinsot (Release, in build/release) if needed, then check the
# bundled planar grasp and fixture problems with the exact geometric test. One JSON line per
# problem goes to stdout; each problem's picture (object, friction cones, forces through o,
# the unresisted push when not force closure) goes to out/<problem>.svg, or
# out/grasps-<line>.svg for the JSON Lines file.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POINSOT_BUILD_DIR:-$root/build/release}"  # override to reuse another build tree
out="$root/out"

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
fi
ninja -C "$build" -j2 poinsot >&2

mkdir -p "$out"
for problem in "$root"/data/*.json "$root"/data/*.jsonl; do
  [ -e "$problem" ] || continue
  grep -q '"dimension": *3' "$problem" && continue  # spatial problems are for check3d
  name="$(basename "$problem")"
  name="${name%.*}"
  "$build/apps/poinsot" check2d "$problem" --svg "$out/$name.svg"
done
echo "pictures written to $out" >&2
