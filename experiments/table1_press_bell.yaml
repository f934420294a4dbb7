# The paper's Table I, Press Bell's column (issue 36): as experiments/table1.yaml (the
# `realistic` operator, each baseline at its authors' settings, 3 training seeds, 50 evaluation
# episodes of seed 4242) at 15000 steps, where every method here has levelled off. 18 cells:
# about 1.5 hours with --jobs 2 on this machine.
#   ohprl experiment run experiments/table1_press_bell.yaml --out runs/table1_press_bell --jobs 2
description: "Table I, Press Bell: HIL-SERL, SiLRI, HG-DAgger, HACO, PVP* and OHP-RL, realistic operator"
tasks: [press_bell]
methods: [hil_serl, silri, hg_dagger, haco, pvp_star, ohp_rl]
operators: [realistic]
seeds: [0, 1, 2]
steps: 15000
eval_episodes: 50
eval_seed: 4242
