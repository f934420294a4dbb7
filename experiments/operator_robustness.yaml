# How good must the operator be? (issue 34): Press Bell, 15000 steps, 3 training seeds, 50
# evaluation episodes on a seed no training used. The operator is today's expert profile with
# one imperfection turned up: the probability that a takeover follows the task's wrong strategy
# (pressing the bell's near rim, systems/tasks/press_bell/expert.h), 0 (clean), 0.25, 0.5,
# 0.75 and 1. The notes predict this knob separates imitation from RL (the correction is still
# locally better than the policy's bad action, but cloning it is wrong):
# ../shared/notes/operator-models.md §4. Each level's own success, with the operator driving
# alone, is measured by scripts/operator_quality.sh and is the figure's x-axis.
# The methods run at the settings of pipelines/methods/ as they stand (see docs/results/
# operator_robustness/README.md for which settings each cell ran with).
#   ohprl experiment run experiments/operator_robustness.yaml --out runs/operator_robustness --jobs 2
description: "Press Bell: methods against the operator's wrong-strategy probability, 3 seeds"
tasks: [press_bell]
methods: [ohp_rl, ohp_rl_without_rl, hg_dagger, silri, hil_serl]
seeds: [0, 1, 2]
steps: 15000
eval_episodes: 50
eval_seed: 4242
variants:
  - {name: clean}
  - {name: wrong25, set: ["systems.operator.params.wrong_prob=0.25"]}
  - {name: wrong50, set: ["systems.operator.params.wrong_prob=0.5"]}
  - {name: wrong75, set: ["systems.operator.params.wrong_prob=0.75"]}
  - {name: wrong100, set: ["systems.operator.params.wrong_prob=1.0"]}
