#!/usr/bin/env bash
# Runs a fixed set of `resy` commands with --json on the shared meshes and generated shapes and
# writes each JSON object (keys that hold timings removed) plus the output files' checksums to
# OUTDIR, so that two builds can be compared with `diff -r`:
#   tools/cli_json_snapshot.sh build/demo/resy /tmp/before
#   tools/cli_json_snapshot.sh build/demo/resy /tmp/after && diff -r /tmp/before /tmp/after
set -u
resy=$(realpath "$1"); out=$(realpath -m "$2")
data=${RESY_EXTERNAL_DATA:-$(dirname "$0")/../../shared/data/meshes}
data=$(realpath "$data")
mkdir -p "$out"; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
normalize() { python3 -c '
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if "seconds" not in k and k not in ("file", "mesh", "output", "out")}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
text = sys.stdin.read()
try:
    print(json.dumps(strip(json.loads(text)), indent=1, sort_keys=True))
except Exception:
    print("NOT JSON:", text[:2000])
'; }
run() { # name, args...
  local name=$1; shift
  "$resy" "$@" --json > "$work/stdout" 2>/dev/null
  local code=$?
  normalize < "$work/stdout" > "$out/$name.json"
  echo "exit $code" >> "$out/$name.json"
}
for s in klein-figure8 boy mobius torus cross-cap sphere; do
  "$resy" generate $s -o $s.off --resolution 24 >/dev/null 2>&1
done
meshes="$data/vcglib_moebius_big.ply $data/mesh_handler_klein_bottle_welded.off $data/open3d_mobius_twists1.ply $data/toggle_klein_open_tube.obj $data/vcglib_kleine_nonmanifold.ply klein-figure8.off boy.off mobius.off torus.off cross-cap.off sphere.off"
for m in $meshes; do
  b=$(basename "$m"); b=${b%.*}
  run info_$b info "$m"
  run orient_$b orient "$m" -o o_$b.off
  run repair_$b repair "$m" -o r_$b.off
  run field_$b field "$m" -N 4 -o f_$b.txt
  run field6_$b field "$m" -N 6 --weights uniform
  run curv_$b field "$m" -N 4 --method curvature
  run stream_$b streamlines "$m" --lines 40 -o s_$b.obj --separatrices x_$b.obj
  run reduce_$b edit "$m" --reduce -o e_$b.txt
  run render_$b render "$m" -o p_$b.png --size 200x200 --seams --boundary --field smooth --singularities --streamlines
  run export_$b export "$m" --seams es_$b.obj --colored ec_$b.ply
  run hatch_$b hatch "$m" --field smooth -o h_$b.svg --size 200x200
done
run demo demo --out demo_out --size 200x200
for f in *.off *.txt *.obj *.png *.svg *.ply demo_out/*.png demo_out/*.obj demo_out/*.txt; do
  [ -f "$f" ] && sha1sum "$f"
done | sort -k2 > "$out/files.sha1"
