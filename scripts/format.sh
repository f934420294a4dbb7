#!/usr/bin/env bash
# Formats every C++ file of the tree with clang-format and the repository's .clang-format, or with
# --check lists the files that differ and exits 1 (the test command runs it so).
set -euo pipefail
cd "$(dirname "$0")/.."

mode=fix
if [ "${1:-}" = "--check" ]; then mode=check; fi
if ! command -v clang-format >/dev/null 2>&1; then
  echo "format: clang-format is not installed (./scripts/setup.sh installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "$mode" = fix ]; then
  clang-format -i --style=file "${files[@]}"
  echo "format: ${#files[@]} files formatted"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  if ! clang-format --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "format: ${#bad[@]} files are not formatted (run ./scripts/format.sh):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "format: ${#files[@]} files formatted as .clang-format says"
