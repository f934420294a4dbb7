# resolved from /work/runs/frozen-8210339/operator_robustness.yaml
description: "Press Bell: methods against the operator's wrong-strategy probability, 3 seeds"
tasks: [press_bell]
methods: [silri, hil_serl, hg_dagger, ohp_rl_without_rl, ohp_rl]
operators: []
seeds: [0, 1, 2]
steps: 15000
eval_episodes: 50
eval_seed: 4242
demos: 20
variants:
  - {name: clean}
  - {name: wrong25, set: ["systems.operator.params.wrong_prob=0.25"]}
  - {name: wrong50, set: ["systems.operator.params.wrong_prob=0.5"]}
  - {name: wrong75, set: ["systems.operator.params.wrong_prob=0.75"]}
  - {name: wrong100, set: ["systems.operator.params.wrong_prob=1.0"]}
overrides: []
