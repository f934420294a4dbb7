# The paper's Table III on Move Sand Bag: SiLRI and OHP-RL with the operator's corrections toward
# the expert's trajectory (the main setting) and redirected away from the unsafe region only
# (safe_region: the "+ SR" rows). 2 methods x 2 variants x 5 seeds of 30000 steps: 20 cells,
# about 8 hours on a 2-core machine with --jobs 2 (docs/performance.md), an hour or two on a
# cluster:
#   ohprl experiment run experiments/table3.yaml --out runs/table3 --jobs 2
#   ohprl experiment run experiments/table3.yaml --out /shared/table3 --backend slurm \
#       --time 03:00:00 --cpus 2
description: "Table III: SiLRI and OHP-RL on Move Sand Bag, trajectory and safe-region interventions"
tasks: [move_sandbag]
methods: [silri, ohp_rl]
seeds: [0, 1, 2, 3, 4]
steps: 30000
eval_episodes: 50
eval_seed: 4242
variants:
  - {name: trajectory}
  - {name: safe_region, set: ["systems.operator.params.mode=safe_region"]}
