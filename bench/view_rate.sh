#!/usr/bin/env bash
# What --view costs the run (issue 20), measured in one go on this machine, under a virtual X
# server of its own: the same Press Bell training with and without the window,
#   1. paced as a person's run is (async, 10 steps a second, 600 steps): the acting rate held and
#      the learner's iterations per second beside it;
#   2. unpaced (sync, 2000 steps, 2 learner iterations per step): steps per second, on one tbb
#      worker and on two (the window then competes with the run for both cores).
# Prints each pair and its ratio. Needs Xvfb and a build with the viewer (libglfw3-dev).
#   ./bench/view_rate.sh [build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
ohprl=$build/apps/ohprl/ohprl
out=$(mktemp -d /tmp/ohprl-view-rate-XXXXXX)
exec 3> "$out/display"
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp > /dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$out"' EXIT
for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
export DISPLAY=:$(head -1 "$out/display")

# the last learner iteration in learner.csv, over the run's wall time
rates() {  # DIR -> "steps/s learner-iterations/s"
  python3 - "$1" <<'PY'
import csv, json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
rows = list(csv.DictReader(open(d + "/learner.csv")))
it = float(rows[-1]["iterations"]) if rows else 0.0
print(f"{s['ticks'] / s['wall_s']:.2f} {it / s['wall_s']:.1f}")
PY
}

run() {  # NAME ARGS...: trains into $out/NAME
  local name=$1
  shift
  "$ohprl" train pipelines/press_bell.yaml --demos 5 --out "$out/$name" "$@" > "$out/$name.log" 2>&1
}

paced=(--set run.training=async --set run.steps_per_second=10 --ticks 600)
run paced "${paced[@]}"
run paced_view "${paced[@]}" --view
run unpaced --ticks 2000
run unpaced_view --ticks 2000 --view
run unpaced2 --ticks 2000 --workers 2
run unpaced2_view --ticks 2000 --workers 2 --view

read -r p_steps p_learn <<< "$(rates "$out/paced")"
read -r pv_steps pv_learn <<< "$(rates "$out/paced_view")"
read -r u_steps _ <<< "$(rates "$out/unpaced")"
read -r uv_steps _ <<< "$(rates "$out/unpaced_view")"
read -r u2_steps _ <<< "$(rates "$out/unpaced2")"
read -r u2v_steps _ <<< "$(rates "$out/unpaced2_view")"
ratio() { python3 -c "print(f'{$1 / $2:.3f}')"; }
echo "Press Bell training, $(nproc) cores; each pair: without --view, with --view, ratio"
echo "async at 10 steps/s, 600 steps: acting $p_steps / $pv_steps steps/s ($(ratio "$pv_steps" "$p_steps")), learner $p_learn / $pv_learn iterations/s ($(ratio "$pv_learn" "$p_learn"))"
echo "sync, unpaced, 2000 steps, 1 worker:  $u_steps / $uv_steps steps/s ($(ratio "$uv_steps" "$u_steps"))"
echo "sync, unpaced, 2000 steps, 2 workers: $u2_steps / $u2v_steps steps/s ($(ratio "$u2v_steps" "$u2_steps"))"
grep -h "frames" "$out"/*_view.log || true
