#!/usr/bin/env bash
# Builds the benchmarks and prints read + cover + report figures for 1M-triangle soups, ReSy and
# the CGAL path side by side (each in its own process, so peak memory is per path).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DRESY_BUILD_BENCHMARKS=ON -DRESY_BUILD_TESTS=OFF >/dev/null
cmake --build build/bench --target bench_surface >/dev/null
dir=$(mktemp -d)
for shape in klein torus; do
  build/bench/bench/bench_surface generate-$shape "$dir/$shape.off" "${1:-1000000}"
  build/bench/bench/bench_surface resy "$dir/$shape.off"
  build/bench/bench/bench_surface cgal "$dir/$shape.off"
done
rm -rf "$dir"
