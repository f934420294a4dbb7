#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz preset: clang, ASan + UBSan), seeds their corpora from the
# shipped files and from small files of every kind ohprl writes (make_fuzz_seeds), and runs each.
#
#   scripts/fuzz.sh                 every target for 60 s
#   scripts/fuzz.sh 300 checkpoint  one target for 300 s
#   OHPRL_FUZZ_RUNS=1000000 scripts/fuzz.sh 0   every target for 10^6 executions, no time limit
#
# Targets: safetensors pipeline demonstrations reward_labels reward_model checkpoint
# robot_protocol.
# The corpora grow in build/fuzz/corpus/<target> from run to run; a crash, leak, hang (10 s for
# one input) or out-of-memory (2 GiB) leaves its input in build/fuzz/artifacts/ and fails the
# script. Reproduce one with build/fuzz/fuzz/<target>_fuzz <file>.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] &&
  targets=(safetensors pipeline demonstrations reward_labels reward_model checkpoint robot_protocol)
runs=${OHPRL_FUZZ_RUNS:--1}

echo "== fuzz: configure and build"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

out=build/fuzz
rm -rf "$out/seeds"
"$out/fuzz/make_fuzz_seeds" "$out/seeds"
mkdir -p "$out/seeds/pipeline"
# the shipped pipelines that load without building a MuJoCo model (a task's scene takes most of
# a second to compile: MuJoCo's XML parser is not ours to fuzz, and it would slow every run)
cp pipelines/learn/*.yaml pipelines/demo/*.yaml pipelines/methods/*.yaml "$out/seeds/pipeline/"
cp models/*.safetensors "$out/seeds/reward_model/"
cp models/*.safetensors "$out/seeds/safetensors/"
mkdir -p "$out/artifacts"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

failed=0
summary=""
for t in "${targets[@]}"; do
  mkdir -p "$out/corpus/$t"
  dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  echo "== fuzz: $t (${seconds} s, runs $runs)"
  log="$out/$t.log"
  set +e
  "$out/fuzz/${t}_fuzz" "$out/corpus/$t" "$out/seeds/$t" "${dict[@]}" \
    -max_total_time="$seconds" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$out/artifacts/$t-" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  corpus=$(ls "$out/corpus/$t" | wc -l)
  if [ $rc -ne 0 ]; then
    failed=1
    summary+=$(printf '%-15s FAILED (exit %d) after %s executions: see %s\n' "$t" "$rc" \
      "${execs:-?}" "$log")$'\n'
    tail -n 40 "$log"
  else
    summary+=$(printf '%-15s %12s executions, no crash, leak or hang; corpus %d files\n' "$t" \
      "${execs:-?}" "$corpus")$'\n'
  fi
done
echo "== fuzz: summary"
printf '%s' "$summary"
exit $failed
