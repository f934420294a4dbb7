#!/usr/bin/env bash
# Checks the code's formatting, then builds and runs every test twice: optimised (release preset)
# and under AddressSanitizer + UndefinedBehaviorSanitizer (asan preset); then the threaded test set
# under ThreadSanitizer (tsan preset: the executors, the async training run, the learner's parallel
# blocks). Tests run one at a time: some of them measure concurrency on the machine's two cores.
#
# The Slurm backend's test submits to a one-node Slurm on this machine (scripts/slurm_local.sh),
# started here and stopped at the end. OHPRL_SLURM_TEST=required (what .ci/run sets) makes a
# cluster that cannot start an error; otherwise it is reported and that one test skips.
set -euo pipefail
cd "$(dirname "$0")/.."

export OHPRL_SLURM_DIR=${OHPRL_SLURM_DIR:-/tmp/ohprl-slurm}
started_here=yes
./scripts/slurm_local.sh running && started_here=no  # someone's cluster: leave it running
if ./scripts/slurm_local.sh start; then
  export SLURM_CONF=$OHPRL_SLURM_DIR/slurm.conf OHPRL_REQUIRE_SLURM=1
  [ "$started_here" = yes ] && trap './scripts/slurm_local.sh stop' EXIT
elif [ "${OHPRL_SLURM_TEST:-}" = required ]; then
  echo "test: the local Slurm cluster did not start (OHPRL_SLURM_TEST=required)" >&2
  exit 1
else
  echo "test: WARNING: no local Slurm (scripts/slurm_local.sh start failed); the Slurm" \
    "backend's submission test will skip" >&2
fi

jobs=$(nproc)
echo "== format: every C++ file as .clang-format says"
./scripts/format.sh --check
for preset in release asan tsan; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  echo "== $preset: test"
  if [ "$preset" = tsan ] && setarch "$(uname -m)" -R true 2>/dev/null; then
    # GCC 12's TSan cannot place its shadow memory under the larger address randomisation of
    # newer kernels (vm.mmap_rnd_bits above 28: "unexpected memory mapping"); without
    # randomisation, for this run only, it always can
    setarch "$(uname -m)" -R ctest --preset "$preset"
  else
    ctest --preset "$preset"
  fi
done
