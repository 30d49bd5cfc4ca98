#!/usr/bin/env bash
# The README's main job: build poinsot (Release, in build/release) if needed, then check the
# bundled planar grasp and fixture problems with the exact geometric test. One JSON line per
# problem goes to stdout; each problem's picture (object, friction cones, forces through o,
# the unresisted push when not force closure) goes to out/<problem>.svg, or
# out/grasps-<line>.svg for the JSON Lines file. The bundled spatial problems (Liu's contacts,
# a fixture on a box) are then checked with FC_Test_1, and the bundled fixture layouts
# (data/fixtures/) analysed: one report per layout, pictures to out/fixture-<layout>.svg/.glb.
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
  name="$(basename "$problem")"
  name="${name%.*}"
  if grep -q '"dimension": *3' "$problem"; then
    "$build/apps/poinsot" check3d "$problem"
  else
    "$build/apps/poinsot" check2d "$problem" --svg "$out/$name.svg"
  fi
done
for layout in "$root"/data/fixtures/*.json; do
  grep -q '"dimension"' "$layout" || continue  # (a load file)
  name="$(basename "$layout" .json)"
  if grep -q '"dimension": *3' "$layout"; then
    "$build/apps/poinsot" fixture analyse "$layout" --out "$out/fixture-$name.glb"
  else
    "$build/apps/poinsot" fixture analyse "$layout" --svg "$out/fixture-$name.svg"
  fi
done
echo "pictures written to $out" >&2
