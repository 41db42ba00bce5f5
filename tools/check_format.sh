#!/usr/bin/env bash
# Every C++ file of the project in the style of .clang-format (docs/style.md): clang-format
# reports the first differences of each file that is not; exit 1 then, 0 when all follow it.
# Usage: tools/check_format.sh [ROOT] [--fix]; --fix rewrites them in place instead.
set -euo pipefail
fix=0
root="$(dirname "$0")/.."
for a in "$@"; do
  if [ "$a" = "--fix" ]; then fix=1; else root=$a; fi
done
cd "$root"
command -v clang-format >/dev/null || { echo "check_format: clang-format is not installed (tools/dev.sh installs it)" >&2; exit 2; }
mapfile -t files < <(find engine app ui python bench tests -name '*.cpp' -o -name '*.h' | sort)
if [ "$fix" = 1 ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" 2>/tmp/check_format.$$; then
    head -4 /tmp/check_format.$$
    bad=$((bad + 1))
  fi
done
rm -f /tmp/check_format.$$
[ "$bad" = 0 ] || { echo "check_format: $bad of ${#files[@]} files differ from .clang-format (tools/check_format.sh --fix)"; exit 1; }
echo "check_format: ${#files[@]} files follow .clang-format"
