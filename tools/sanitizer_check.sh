#!/usr/bin/env bash
# Builds ReSy with AddressSanitizer + UndefinedBehaviorSanitizer (warnings as errors) in build-asan
# and runs tests there; every finding aborts the test that triggered it.
#
#   tools/sanitizer_check.sh --core   the layers that read untrusted input and do the numerics (IO,
#                                     core, surface, repair, shapes, topology, field), their unit
#                                     tests without the [tool] cases; what CI runs (~10 min on 2 cores)
#   tools/sanitizer_check.sh --all    every layer, the tool, the examples and the whole suite
#                                     (~25 min on 2 cores): run it before a release or a stop
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:---core}
case "$mode" in --core | --all) ;; *)
  echo "usage: tools/sanitizer_check.sh [--core|--all]" >&2
  exit 2
  ;;
esac
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# -O1 with line tables: a quicker build than -O2 -g, and still readable reports. Not built: the
# Python module (the interpreter is not sanitized, so its test runs in the normal build only).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" -DRESY_SANITIZE=ON \
  -DRESY_STRICT=ON -DRESY_BUILD_PYTHON=OFF >/dev/null
if [ "$mode" = --all ]; then
  cmake --build build-asan
  # not run: the header test (a compile check, nothing to sanitize)
  ctest --test-dir build-asan --output-on-failure -j2 -E '^headers:'
  exit 0
fi
layers="IO core surface repair shapes topology field"
targets=""
for layer in $layers; do targets="$targets resy_tests_$layer"; done
# shellcheck disable=SC2086
cmake --build build-asan --target $targets
# The [tool] cases run the resy binary, which this mode does not build; they run in the normal
# build and under --all. Two layers at a time, each into its own log.
logs=$(mktemp -d)
failed=0
printf '%s\n' $layers | xargs -P2 -I{} sh -c \
  'if env -u RESY_BINARY build-asan/test/resy_tests_{} "~[tool]" >"$0/{}.log" 2>&1; then echo "sanitized {}: passed"; else echo "sanitized {}: FAILED"; exit 1; fi' \
  "$logs" || failed=1
for layer in $layers; do
  if ! grep -q "All tests passed" "$logs/$layer.log"; then
    echo "---- $layer ----"
    tail -n 80 "$logs/$layer.log"
    failed=1
  else
    tail -n 2 "$logs/$layer.log" | sed "s/^/$layer: /"
  fi
done
rm -rf "$logs"
exit $failed
