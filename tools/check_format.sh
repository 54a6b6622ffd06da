#!/usr/bin/env bash
# Checks that every C++ file in git follows .clang-format (CGAL's settings, 120 columns).
# usage: tools/check_format.sh        (tools/check_format.sh --fix rewrites the files instead)
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || command -v clang-format)
mapfile -t files < <(git ls-files '*.h' '*.cpp')
if [ "${1:-}" = --fix ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check_format: not formatted by .clang-format (run tools/check_format.sh --fix): %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: the ${#files[@]} C++ files follow .clang-format"
