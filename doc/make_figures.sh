#!/usr/bin/env bash
# Regenerates the pictures in doc/fig/ with the resy tool (deterministic: same binary, same bytes).
#   doc/make_figures.sh [path/to/resy]     (default: $RESY, else the first build/*/demo/resy found)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
resy="${1:-${RESY:-}}"
if [[ -z "$resy" ]]; then
  resy="$(ls -1 "$here"/../build/*/demo/resy 2>/dev/null | head -n 1 || true)"
fi
if [[ -z "$resy" || ! -x "$resy" ]]; then
  echo "make_figures.sh: no resy binary (build it, or pass its path)" >&2
  exit 2
fi
out="$here/fig"
mkdir -p "$out"

# The figure-8 Klein bottle (the built-in default surface): one-sided, so both side colours show,
# and the colour flips across the green seam of the displayed section.
"$resy" render --shape klein-figure8 --resolution 48 -o "$out/klein_figure8_seams.png" --size 600x600 --seams

# A Moebius band with its boundary and seam, and evenly spaced streamlines of its smoothest
# 4-direction field: the lines run across the seam undisturbed (the field does not see it).
"$resy" render --shape mobius --resolution 64 -o "$out/mobius_field.png" --size 600x600 --view -30,40 \
  --seams --boundary --field smooth -N 4 --streamlines

# Boy's surface (Bryant-Kusner), seen from below: streamlines and singularities of the smoothest
# 4-direction field (red positive, blue negative index; the numerators add up to N chi = 4).
"$resy" render --shape boy-bryant-kusner --resolution 64 -o "$out/boy_field.png" --size 480x480 --view 0,-60 --separation 16 \
  --seams --field smooth -N 4 --streamlines --singularities

# Pen-and-ink hatching of the Klein bottle along the same kind of field (SVG, with a PNG preview).
"$resy" hatch --shape klein-figure8 --resolution 48 --field smooth -N 4 -o "$out/klein_hatching.svg" \
  --preview "$out/klein_hatching.png" --size 600x600

ls -l "$out"
