# The paper's Table I on its two hard tasks (issue 36): five baselines and OHP-RL on Push Ball
# and Move Sand Bag, 3 training seeds of 30000 steps, with the `realistic` operator profile
# (pipelines/operators/realistic.yaml; docs/operators.md) and each baseline at its authors'
# settings (pipelines/methods/, docs/methods.md; the tuning sweep's choices,
# experiments/baseline_sweep.yaml, go into the overlays before this runs); each cell evaluated on
# 50 episodes of seed 4242, which no training uses. 36 cells of 30000 steps: about 8 hours on
# this 2-core machine with --jobs 2 (docs/performance.md), an hour on a cluster. Press Bell's
# column, at 15000 steps, is experiments/table1_press_bell.yaml.
#   ohprl experiment run experiments/table1.yaml --out runs/table1 --jobs 2
#   ohprl experiment run experiments/table1.yaml --out /shared/table1 --backend slurm \
#       --time 01:00:00 --cpus 1
description: "Table I: HIL-SERL, SiLRI, HG-DAgger, HACO, PVP* and OHP-RL on Push Ball and Move Sand Bag, realistic operator"
tasks: [push_ball, move_sandbag]
methods: [hil_serl, silri, hg_dagger, haco, pvp_star, ohp_rl]
operators: [realistic]
seeds: [0, 1, 2]
steps: 30000
eval_episodes: 50
eval_seed: 4242
