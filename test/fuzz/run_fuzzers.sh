#!/usr/bin/env bash
# Builds the fuzz targets with clang (libFuzzer + ASan + UBSan) and runs each for a bounded time on
# a seed corpus of small valid files (with byte-order marks, signed zeros and trailing records).
# Prints executions and crashes per target.
# usage: test/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET=60] [TARGET...]   (targets: off obj ply_ascii stl_ascii field_files)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
shift || true
targets=${*:-off obj ply_ascii stl_ascii field_files}
build=build/fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1"
CC=clang CXX=clang++ cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRESY_BUILD_TESTS=OFF \
  -DRESY_BUILD_DEMOS=OFF -DRESY_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
names=""
for t in $targets; do [ "$t" = field_files ] && names="$names fuzz_field_files" || names="$names fuzz_read_$t"; done
cmake --build $build -j2 --target $names >/dev/null

corpus=$build/corpus
mkdir -p $corpus/off $corpus/obj $corpus/ply_ascii $corpus/stl_ascii $corpus/field_files
bom=$'\xef\xbb\xbf'
# Seeds: the first byte is the options byte read by the target.
printf '\0OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n4 1 3 2 0\n' > $corpus/off/seed
printf '\0%sOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 1 2\n' "$bom" > $corpus/off/seed_bom_trailing
printf '\0OFF 3 1 0 -0 0 0 1 -0.0 0 0 1 0 3 0 1 2\n' > $corpus/off/seed_one_line
printf '\0v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2/1 3//2\nf -1 -2 -3 1\n' > $corpus/obj/seed
printf '\0%sv -0 0 0\nv 1 -0.0 0\nv 0 1 0\nf 1 2 3\n' "$bom" > $corpus/obj/seed_bom_signed_zero
ply_head='ply\nformat %s 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
printf "\\0${ply_head}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" ascii > $corpus/ply_ascii/seed
printf "\\0%s${ply_head}-0 0 0\n1 -0 0\n0 1 0\n3 0 1 2\n3 2 1 0\n" "$bom" ascii > $corpus/ply_ascii/seed_bom_trailing
printf "\\0${ply_head}" binary_little_endian > $corpus/ply_ascii/seed_binary
head -c 36 /dev/zero >> $corpus/ply_ascii/seed_binary
printf '\003\001\000\000\000\000\000\000\000\000\000\000\000' >> $corpus/ply_ascii/seed_binary
printf '\0solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' > $corpus/stl_ascii/seed
printf '\0%ssolid t\nfacet normal 0 0 1\nouter loop\nvertex -0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 -0 0\nendloop\nendfacet\nendsolid t\n' "$bom" > $corpus/stl_ascii/seed_bom_signed_zero
# binary STL: a count of 1, two records (the second one trailing), one -0.0 corner
{ printf '\0'; head -c 80 /dev/zero; printf '\001\000\000\000'
  for r in 1 2; do head -c 12 /dev/zero; head -c 8 /dev/zero; printf '\000\000\000\200'; printf '\000\000\200\077'; head -c 8 /dev/zero
    head -c 4 /dev/zero; printf '\000\000\200\077'; head -c 4 /dev/zero; printf '\000\000'; done; } > $corpus/stl_ascii/seed_binary_signed_zero_trailing
for f in ../shared/data/meshes/*.off; do [ -f "$f" ] && { printf '\0'; cat "$f"; } > $corpus/off/$(basename "$f"); done 2>/dev/null || true
for f in ../shared/data/meshes/*.ply; do [ -f "$f" ] && { printf '\0'; cat "$f"; } > $corpus/ply_ascii/$(basename "$f"); done 2>/dev/null || true
if [[ " $targets " == *" field_files "* ]]; then
  RESY_FUZZ_WRITE_SEEDS=$corpus/field_files $build/test/fuzz/fuzz_field_files
fi

status=0
for target in $targets; do
  binary=$build/test/fuzz/fuzz_read_$target
  [ "$target" = field_files ] && binary=$build/test/fuzz/fuzz_field_files
  log=$build/fuzz_$target.log
  if $binary -max_total_time=$seconds -max_len=65536 -rss_limit_mb=2048 -timeout=60 \
       -artifact_prefix=$build/crash_${target}_ $corpus/$target >$log 2>&1; then
    result="no crash"
  else
    result="CRASH (see $log and $build/crash_${target}_*)"
    status=1
  fi
  runs=$(grep -o 'Done [0-9]* runs' $log | grep -o '[0-9]*' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' $log | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "fuzz $target: $runs executions in $seconds s, coverage $cov edges, corpus $(ls $corpus/$target | wc -l) files, $result"
done
exit $status
