#!/usr/bin/env bash
# Trains a reward classifier on recorded labels for every width, step count and split seed below,
# and prints one line each: the threshold validation chose, held-out precision and recall, and
# the same on a second label file (another seed's episodes). How the spread of docs/vision-notes.md
# ("The image classifier's frontier") was measured:
#   scripts/classifier_sweep.sh LABELS.safetensors OTHER.safetensors OUT_DIR [OHPRL]
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 LABELS.safetensors OTHER.safetensors OUT_DIR [OHPRL]" >&2
  exit 2
fi
labels=$1 other=$2 out=$3 ohprl=${4:-build/release/apps/ohprl/ohprl}
mkdir -p "$out"
for hidden in 64 32 128; do
  for steps in 1000 3000 6000; do
    for seed in 0 1 2; do
      name="h${hidden}-s${steps}-r${seed}"
      printf 'hidden: [%s, %s]\nsteps: %s\nbatch: 256\nlearning_rate: 1.0e-3\nvalidation: 0.15\nholdout: 0.2\nmin_precision: 0.99\nseed: %s\n' \
        "$hidden" "$hidden" "$steps" "$seed" > "$out/$name.yaml"
      "$ohprl" reward-classifier train "$labels" --settings "$out/$name.yaml" \
        --out "$out/$name.safetensors" > "$out/$name.log"
      "$ohprl" reward-classifier evaluate "$out/$name.safetensors" "$other" >> "$out/$name.log"
      threshold=$(grep -o 'threshold [0-9.e+-]*' "$out/$name.log" | head -1 | cut -d' ' -f2 || true)
      held=$(grep 'held out:' "$out/$name.log" | grep -o 'precision [0-9.]*%, recall [0-9.]*%')
      again=$(grep -o 'precision [0-9.]*%, recall [0-9.]*%' "$out/$name.log" | tail -1)
      echo "$name threshold $threshold | held out $held | other seed $again"
    done
  done
done
