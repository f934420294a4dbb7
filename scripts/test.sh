#!/usr/bin/env bash
# Checks the code's formatting, then builds and runs every test twice: optimised (release preset)
# and under AddressSanitizer + UndefinedBehaviorSanitizer (asan preset). Tests run one at a time:
# some of them measure concurrency on the machine's two cores.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=$(nproc)
echo "== format: every C++ file as .clang-format says"
./scripts/format.sh --check
for preset in release asan; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  echo "== $preset: test"
  ctest --preset "$preset"
done
