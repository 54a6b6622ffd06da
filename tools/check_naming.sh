#!/usr/bin/env bash
# Checks the naming rules of .clang-tidy (style: Leading_upper_snake types, lower_snake functions and
# variables, CamelCase template parameters, RESY_ macros) on every public header, through one
# translation unit that includes them all (one parse of CGAL instead of one per file).
# First it checks the checker: a probe header with the names BadName and badName must be flagged.
# usage: tools/check_naming.sh [BUILD_DIR=build]   (BUILD_DIR/include has the generated ReSy/version.h)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tidy=$(command -v clang-tidy-14 || command -v clang-tidy)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The public headers: top-level and every layer folder except internal/ (whose named-parameter tags
# follow CGAL's lower-case enum convention on purpose).
layers=$(cd include/ReSy && find . -mindepth 1 -maxdepth 1 -type d ! -name internal -printf '%f|' | sed 's/|$//')
filter="--header-filter=.*/include/ReSy/([A-Za-z0-9_]+\\.h|($layers)/.*)"
flags=(-std=c++17 "-I$PWD/include" "-I$PWD/$build/include" -isystem /usr/include/eigen3)

mkdir -p "$work/include/ReSy"
printf 'namespace ReSy {\nstruct BadName {};\ninline int badName() { return 0; }\n}\n' > "$work/include/ReSy/probe.h"
printf '#include <ReSy/probe.h>\n' > "$work/probe.cpp"
if "$tidy" --quiet --config-file=.clang-tidy "$filter" "$work/probe.cpp" -- "${flags[@]}" "-I$work/include" >"$work/probe.log" 2>&1 ||
   [ "$(grep -c 'invalid case style' "$work/probe.log")" -ne 2 ]; then
  echo "check_naming: the checker does not flag the probe's two bad names:" >&2
  cat "$work/probe.log" >&2
  exit 1
fi

find include/ReSy -name '*.h' ! -path 'include/ReSy/internal/*' | sort | sed 's|^include/\(.*\)$|#include <\1>|' > "$work/all.cpp"
count=$(wc -l < "$work/all.cpp")
if ! "$tidy" --quiet --config-file=.clang-tidy "$filter" "$work/all.cpp" -- "${flags[@]}" >"$work/all.log" 2>&1; then
  grep -E 'warning:|error:' "$work/all.log" | sort -u >&2 || cat "$work/all.log" >&2
  echo "check_naming: names in the public headers break the naming rules (.clang-tidy)" >&2
  exit 1
fi
echo "check_naming: the $count public headers follow the naming rules"
