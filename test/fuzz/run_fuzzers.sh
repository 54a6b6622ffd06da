#!/usr/bin/env bash
# Builds the reader fuzz targets with clang (libFuzzer + ASan + UBSan) and runs each for a bounded
# time on a seed corpus of small valid files. Prints executions and crashes per target.
# usage: test/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET=60]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=build/fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1"
CC=clang CXX=clang++ cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRESY_BUILD_TESTS=OFF \
  -DRESY_BUILD_DEMOS=OFF -DRESY_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build $build --target fuzz_read_off fuzz_read_obj fuzz_read_ply_ascii fuzz_read_stl_ascii >/dev/null

corpus=$build/corpus
mkdir -p $corpus/off $corpus/obj $corpus/ply_ascii $corpus/stl_ascii
# Seeds: the first byte is the options byte read by the target.
printf '\0OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n4 1 3 2 0\n' > $corpus/off/seed
printf '\0v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2/1 3//2\nf -1 -2 -3 1\n' > $corpus/obj/seed
printf '\0ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > $corpus/ply_ascii/seed
printf '\0ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' > $corpus/ply_ascii/seed_binary
head -c 36 /dev/zero >> $corpus/ply_ascii/seed_binary
printf '\003\001\000\000\000\000\000\000\000\000\000\000\000' >> $corpus/ply_ascii/seed_binary
printf '\0solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' > $corpus/stl_ascii/seed
for f in ../shared/data/meshes/*.off; do [ -f "$f" ] && { printf '\0'; cat "$f"; } > $corpus/off/$(basename "$f"); done 2>/dev/null || true
for f in ../shared/data/meshes/*.ply; do [ -f "$f" ] && { printf '\0'; cat "$f"; } > $corpus/ply_ascii/$(basename "$f"); done 2>/dev/null || true

status=0
for target in off obj ply_ascii stl_ascii; do
  log=$build/fuzz_$target.log
  if $build/test/fuzz/fuzz_read_$target -max_total_time=$seconds -max_len=65536 -rss_limit_mb=2048 \
       -artifact_prefix=$build/crash_${target}_ $corpus/$target >$log 2>&1; then
    result="no crash"
  else
    result="CRASH (see $log and $build/crash_${target}_*)"
    status=1
  fi
  runs=$(grep -o 'Done [0-9]* runs' $log | grep -o '[0-9]*' || echo "?")
  echo "fuzz_read_$target: $runs executions in $seconds s, $result"
done
exit $status
