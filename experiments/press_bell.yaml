# The paper's Press Bell comparisons in one matrix: Table I's column (HIL-SERL, SiLRI,
# HG-DAgger, HACO, PVP* and OHP-RL) and Table II (OHP-RL against beta fixed at 0.5, the gate's
# target fixed at 0.5, and the actor without the RL terms), 3 seeds of 15000 steps: 27 cells,
# about 3 hours with --jobs 2 on a 2-core machine (docs/performance.md). Its results are in
# docs/results/.
#   ohprl experiment run experiments/press_bell.yaml --out runs/press_bell --jobs 2
description: "Press Bell: Table I's methods and Table II's ablations, 3 seeds"
tasks: [press_bell]
methods: [hil_serl, silri, hg_dagger, haco, pvp_star, ohp_rl, ohp_rl_fixed_beta,
          ohp_rl_off_target, ohp_rl_without_rl]
seeds: [0, 1, 2]
steps: 15000
eval_episodes: 50
eval_seed: 4242
