#!/usr/bin/env bash
# Regenerates the surface-design pictures doc/fig/design_*.png with the resy tool (doc/design.md).
#   doc/make_design_figures.sh [path/to/resy]     (default: $RESY, else the first build*/demo/resy found)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
resy="${1:-${RESY:-}}"
if [[ -z "$resy" ]]; then
  resy="$(ls -1 "$here"/../build/demo/resy "$here"/../build*/demo/resy "$here"/../build/*/demo/resy 2>/dev/null | head -n 1 || true)"
fi
if [[ -z "$resy" || ! -x "$resy" ]]; then
  echo "make_design_figures.sh: no resy binary (build it, or pass its path)" >&2
  exit 2
fi
out="$here/fig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# A sphere of resolution n (grid 2n x n) and the latitude rows j = 3 and n - 3 as loops: each row's
# points are vertices, so `resy loop --points` snaps them exactly.
n=16
"$resy" generate sphere --resolution $n -o "$work/sphere.obj" > /dev/null
latitude() { awk -v n=$n -v j=$1 'BEGIN { pi = atan2(0, -1); for(i = 0; i < 2 * n; ++i) {
  u = 2 * pi * i / (2 * n); v = pi * j / n; printf "%.17g %.17g %.17g\n", sin(v) * cos(u), sin(v) * sin(u), cos(v) } }'; }
latitude 3 > "$work/north.txt"
latitude $((n - 3)) > "$work/south.txt"
"$resy" loop "$work/sphere.obj" --points "$work/north.txt" -o "$work/north.loop" > /dev/null
"$resy" loop "$work/sphere.obj" --points "$work/south.txt" -o "$work/south.loop" > /dev/null

# Each canonical part replacing the north polar cap (paper Fig. 10).
for part in disk mobius cross-cap handle cross-handle klein-bottle; do
  "$resy" attach "$work/sphere.obj" --loop "$work/north.loop" --part $part -o "$work/$part.obj" > /dev/null
  "$resy" render "$work/$part.obj" -o "$out/design_$part.png" --size 320x320 --view 30,20 --seams > /dev/null
done

# A tube between the two polar holes: a handle (torus) and, twisted, a cross-handle (Klein bottle).
"$resy" attach "$work/sphere.obj" --loop "$work/north.loop" --loop "$work/south.loop" --part handle -o "$work/tube.obj" > /dev/null
"$resy" render "$work/tube.obj" -o "$out/design_tube.png" --size 320x320 --view 30,10 --seams > /dev/null
"$resy" attach "$work/sphere.obj" --loop "$work/north.loop" --loop "$work/south.loop" --part handle --twisted -o "$work/twisted.obj" > /dev/null
"$resy" render "$work/twisted.obj" -o "$out/design_twisted_tube.png" --size 320x320 --view 30,10 --seams > /dev/null

# Handle removal on the torus (the meridian u = 0): a sphere.
"$resy" generate torus --resolution $n -o "$work/torus.obj" > /dev/null
awk -v n=$n 'BEGIN { pi = atan2(0, -1); for(j = 0; j < n; ++j) { v = 2 * pi * j / n; printf "%.17g 0 %.17g\n", 1 + 0.4 * cos(v), 0.4 * sin(v) } }' > "$work/meridian.txt"
"$resy" loop "$work/torus.obj" --points "$work/meridian.txt" -o "$work/meridian.loop" > /dev/null
"$resy" cut-handle "$work/torus.obj" --loop "$work/meridian.loop" -o "$work/cut.obj" > /dev/null
"$resy" render "$work/cut.obj" -o "$out/design_cut_handle.png" --size 320x320 --view 60,35 > /dev/null

# A Hopf link of two tori (linking number 1), and a knotted tube beside a knotted Moebius band, both
# along the (2,3) torus knot (paper Figs. 12, 13, as geometry).
"$resy" link shape:torus shape:torus --transform 1:90,0,0,1,0,0 -o "$work/hopf.obj" > /dev/null
"$resy" render "$work/hopf.obj" -o "$out/design_hopf.png" --size 320x320 --view 30,30 > /dev/null
"$resy" link shape:torus-knot:resolution=24 shape:mobius-knot:resolution=24 --transform 1:0,0,0,6.5,0,0 -o "$work/knots.obj" > /dev/null
"$resy" render "$work/knots.obj" -o "$out/design_knots.png" --size 480x240 --view 0,50 --boundary > /dev/null

ls -l "$out"/design_*.png
