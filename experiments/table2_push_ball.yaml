# The paper's Table II on Push Ball (issue 36): whether OHP-RL's ablations (beta fixed at 0.5;
# the gate's target 0.5; the actor without the RL terms) separate on a harder task than Press
# Bell. The `realistic` operator, 3 training seeds of 30000 steps, 50 evaluation episodes of
# seed 4242: 12 cells, about 3 hours with --jobs 2 on this machine. Press Bell's is
# experiments/table2.yaml (with --set operators=[realistic] for the same operator).
#   ohprl experiment run experiments/table2_push_ball.yaml --out runs/table2_push_ball --jobs 2
description: "Table II on Push Ball: OHP-RL and its ablations, realistic operator"
tasks: [push_ball]
methods: [ohp_rl, ohp_rl_fixed_beta, ohp_rl_off_target, ohp_rl_without_rl]
operators: [realistic]
seeds: [0, 1, 2]
steps: 30000
eval_episodes: 50
eval_seed: 4242
