# resolved from experiments/press_bell.yaml
description: "Press Bell: Table I's methods and Table II's ablations, 3 seeds"
tasks: [press_bell]
methods: [ohp_rl, ohp_rl_fixed_beta, ohp_rl_off_target]
seeds: [0, 1, 2]
steps: 15000
eval_episodes: 50
eval_seed: 4242
demos: 20
variants:
  []
overrides:
  []
