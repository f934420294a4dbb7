# The paper's Table I: five baselines and OHP-RL on the three tasks, 5 training seeds, each cell
# evaluated on 50 held-out episodes (evaluation seed 4242, never a training seed). 90 cells of
# 30000 steps: about 30 hours on a 2-core machine (docs/performance.md), an evening on Slurm.
# The Press Bell column here, 3 seeds of 15000 steps:
#   ohprl experiment run experiments/table1.yaml --out runs/table1-pb --jobs 2 \
#       --set tasks=[press_bell] --set seeds=[0,1,2] --set steps=15000
description: "Table I: HIL-SERL, SiLRI, HG-DAgger, HACO, PVP* and OHP-RL on every task"
tasks: [press_bell, push_ball, move_sandbag]
methods: [hil_serl, silri, hg_dagger, haco, pvp_star, ohp_rl]
seeds: [0, 1, 2, 3, 4]
steps: 30000
eval_episodes: 50
eval_seed: 4242
