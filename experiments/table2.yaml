# The paper's Table II on Press Bell: OHP-RL against its three ablations (beta fixed at 0.5; the
# gate's target 0.5; the actor without the RL terms), 3 seeds of 15000 steps: 12 cells, about
# 3 hours with --jobs 2 on a 2-core machine.
#   ohprl experiment run experiments/table2.yaml --out runs/table2 --jobs 2
description: "Table II: OHP-RL and its ablations on Press Bell"
tasks: [press_bell]
methods: [ohp_rl, ohp_rl_fixed_beta, ohp_rl_off_target, ohp_rl_without_rl]
seeds: [0, 1, 2]
steps: 15000
eval_episodes: 50
eval_seed: 4242
