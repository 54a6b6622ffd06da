#!/usr/bin/env bash
# Regenerates the synthesis pictures doc/fig/synthesis_*.png with the resy tool (doc/synthesis.md).
#   doc/make_synthesis_figures.sh [path/to/resy]   (default: $RESY, else the first build*/demo/resy found)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
resy="${1:-${RESY:-}}"
if [[ -z "$resy" ]]; then
  resy="$(ls -1 "$here"/../build*/demo/resy "$here"/../build/*/demo/resy 2>/dev/null | head -n 1 || true)"
fi
if [[ -z "$resy" || ! -x "$resy" ]]; then
  echo "make_synthesis_figures.sh: no resy binary (build it, or pass its path)" >&2
  exit 2
fi
out="$here/fig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# Seamless maps of the built-in figure-8 Klein bottle (9216 triangles, 96 seam edges): a 4-map with
# about 300 quads and a 6-map with about 600 triangles.
"$resy" param -N 4 --faces 300 -o "$work/klein4.obj"
"$resy" param -N 6 --faces 600 -o "$work/klein6.obj"

# A p4m checker and a p6m honeycomb read through the maps: both run on across the green seam, where
# the transitions reflect.
"$resy" texture --param "$work/klein4.obj" --pattern checker -o "$out/synthesis_texture.png" --size 480x480
"$resy" texture --param "$work/klein6.obj" --pattern hex -o "$out/synthesis_texture_hex.png" --size 480x480

# Geometry synthesis: three levels of 1-to-4 splits and a pseudo-scalar height (h(Mx+t) = det(M) h(x))
# along the section's normal on a coarser 4-map (about 150 quads); no tear at the seam.
"$resy" param -N 4 --faces 150 -o "$work/klein4_coarse.obj"
"$resy" displace --param "$work/klein4_coarse.obj" --pattern pseudo --levels 3 -o "$work/displaced.obj" \
  --picture "$out/synthesis_displaced.png" --size 480x480

# Stripes along the smoothest line field of Boy's surface (Bryant-Kusner), seen from below: red dots
# are the field's half-index singularities, blue dots the branch points the stripes need besides.
"$resy" generate boy-bryant-kusner --resolution 64 -o "$work/boy.off"
"$resy" stripes "$work/boy.off" --frequency 2 --picture "$out/synthesis_stripes.png" --size 480x480 --view 0,-60

ls -l "$out"/synthesis_*.png
