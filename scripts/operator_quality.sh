#!/usr/bin/env bash
# Each operator profile's own quality: the simulated operator drives whole episodes alone
# (pipelines/base/ohp.yaml's operator_alone mode: it takes over every step, in segments drawn as
# in training), on each task, and its success rate and mean execution time are printed as the
# table of docs/operators.md. Press Bell also gets the wrong-strategy levels of
# experiments/operator_robustness.yaml (the x-axis of its figure).
#   ./scripts/operator_quality.sh [OUT] [EPISODES] [SEED]
# OHPRL_BIN names the ohprl binary (default build/release/apps/ohprl/ohprl).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/operator_quality}
episodes=${2:-100}
seed=${3:-9100}  # no training or evaluation seed of the experiments
bin=${OHPRL_BIN:-build/release/apps/ohprl/ohprl}
mkdir -p "$out"

# one row: the operator alone on TASK with ARGS, as "success % | mean time s"
alone() {
  local task=$1 name=$2
  shift 2
  local dir="$out/$task/$name"
  if [ ! -f "$dir/alone.json" ]; then
    rm -rf "$dir"
    mkdir -p "$(dirname "$dir")"
    "$bin" run "pipelines/$task.yaml" --mode operator_alone --episodes "$episodes" --seed "$seed" \
      --out "$dir" --json "$dir.json" "$@" >"$dir.log" 2>&1
    mv "$dir.json" "$dir/alone.json"
  fi
  local rate time
  rate=$(sed -n 's/.*"success_rate": *\([0-9.eE+-]*\).*/\1/p' "$dir/alone.json")
  time=$(sed -n 's/.*"mean_time_s": *\([0-9.eE+-]*\|null\).*/\1/p' "$dir/alone.json")
  awk -v r="$rate" -v t="$time" -v task="$task" -v name="$name" 'BEGIN {
    printf "| %s | %s | %.0f | %s |\n", task, name, 100 * r, (t == "null" || t == "") ? "-" : sprintf("%.2f", t) }'
}

echo "| task | operator | success % | mean time (s) |"
echo "|---|---|---|---|"
for task in press_bell push_ball move_sandbag; do
  for profile in expert realistic novice careless; do
    alone "$task" "$profile" --operator "$profile"
  done
done
for p in 0.25 0.5 0.75 1.0; do
  alone press_bell "expert+wrong_prob=$p" --set "systems.operator.params.wrong_prob=$p"
done
echo
echo "$episodes episodes each, seed $seed ($bin, $(git rev-parse --short HEAD))"
