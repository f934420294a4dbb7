# How good must the operator be, on a harder task (issue 34, item 5's second part): Push Ball at
# the clean level and at the level that separated the methods most on Press Bell (every takeover
# following the wrong strategy, p = 1: OHP-RL 96% against 41% and below for the others,
# docs/results/operator_robustness/). Push Ball's wrong strategy pushes the ball from the goal's
# side, away from it (systems/tasks/push_ball/expert.h). 3 training seeds of 30000 steps (Push
# Ball's length in Table I), 50 evaluation episodes of seed 4242; the baselines at the settings
# pipelines/methods/ holds when it runs (after issue 35's sweep). 30 cells: about 2.5 hours with
# --jobs 2 on this machine.
#   ohprl experiment run experiments/operator_robustness_push_ball.yaml \
#       --out runs/operator_robustness_push_ball --jobs 2
description: "Push Ball: methods with the clean operator and with every takeover wrong, 3 seeds"
tasks: [push_ball]
methods: [ohp_rl, ohp_rl_without_rl, hg_dagger, silri, hil_serl]
seeds: [0, 1, 2]
steps: 30000
eval_episodes: 50
eval_seed: 4242
variants:
  - {name: clean}
  - {name: wrong100, set: ["systems.operator.params.wrong_prob=1.0"]}
