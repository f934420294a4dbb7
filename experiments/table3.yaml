# The paper's Table III on Move Sand Bag: SiLRI and OHP-RL with the operator's corrections toward
# the expert's trajectory (the main setting) and redirected away from the unsafe region only
# (safe_region: the "+ SR" rows), with the `realistic` operator of Table I (issue 36). 2 methods
# x 2 variants x 3 seeds of 30000 steps: 12 cells, about 5 hours on a 2-core machine with
# --jobs 2 (docs/performance.md), an hour on a cluster:
#   ohprl experiment run experiments/table3.yaml --out runs/table3 --jobs 2
#   ohprl experiment run experiments/table3.yaml --out /shared/table3 --backend slurm \
#       --time 03:00:00 --cpus 2
description: "Table III: SiLRI and OHP-RL on Move Sand Bag, trajectory and safe-region interventions, realistic operator"
tasks: [move_sandbag]
methods: [silri, ohp_rl]
operators: [realistic]
seeds: [0, 1, 2]
steps: 30000
eval_episodes: 50
eval_seed: 4242
variants:
  - {name: trajectory}
  # the realistic operator's knobs that shape a trajectory correction do not apply to a move out
  # of the unsafe region (its reaction time, misses and patience still do)
  - name: safe_region
    set: ["systems.operator.params.mode=safe_region", "systems.operator.params.wrong_prob=0",
          "systems.operator.params.perception_lag=0", "systems.operator.params.correction_gain=1",
          "systems.operator.params.noise_cv=0"]
