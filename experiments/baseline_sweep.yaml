# One tuning budget for every method (issue 35): each method's most sensitive setting at three
# values, its own value (its overlay's: the authors', or OHP-RL's) and one on either side, on
# training seeds 0 and 1 at 15000 steps of Press Bell with the default (expert) operator; 50
# evaluation episodes on seed 4242. The value with the higher pooled success is chosen, the own
# value on a tie (a difference inside both 95% Wilson intervals is one), and then run on training
# seeds 2, 3 and 4 (experiments/press_bell_faithful.yaml).
# OHP-RL gets the same sweep and no more.
#   method      setting                          values (own in the middle)
#   ohp_rl      guided lambda_pref               5, 20, 80
#   hil_serl    base target_entropy_per_dimension -2, -0.5, 0 (-0.5: -|A|/2, sac.py:414-415;
#               -1.4 would be the same spread in metres at our 5 cm step against its 2 cm)
#   silri       multiplier margin                0.08, 0.2, 0.5 (0.08: its 4 mm in our units)
#   pvp_star    base alignment_bound             0.03, 0.1, 1.0 (1.0: PVP's own q_value_bound)
#   haco        base proxy_weight                5, 20, 80 (20: c_p 10 beside 1/2 MSE)
#   hg_dagger   learner actor_learning_rate      1e-4, 3e-4, 1e-3 (it has no other weight)
#   ohprl experiment run experiments/baseline_sweep.yaml --out runs/baseline_sweep --jobs 2
description: "Press Bell: each method's key setting at 3 values, seeds 0 and 1 (the tuning budget)"
tasks: [press_bell]
methods: [ohp_rl, hil_serl, silri, pvp_star, haco, hg_dagger]
seeds: [0, 1]
steps: 15000
eval_episodes: 50
eval_seed: 4242
variants:
  - {name: own}
  - {name: lambda5, methods: [ohp_rl], set: ["systems.guided.params.lambda_pref=5"]}
  - {name: lambda80, methods: [ohp_rl], set: ["systems.guided.params.lambda_pref=80"]}
  - {name: ent-2, methods: [hil_serl],
     set: ["systems.base.params.target_entropy_per_dimension=-2"]}
  - {name: ent0, methods: [hil_serl], set: ["systems.base.params.target_entropy_per_dimension=0"]}
  - {name: margin0.08, methods: [silri], set: ["systems.multiplier.params.margin=0.08"]}
  - {name: margin0.5, methods: [silri], set: ["systems.multiplier.params.margin=0.5"]}
  - {name: bound0.03, methods: [pvp_star], set: ["systems.base.params.alignment_bound=0.03"]}
  - {name: bound1, methods: [pvp_star], set: ["systems.base.params.alignment_bound=1.0"]}
  - {name: proxy5, methods: [haco], set: ["systems.base.params.proxy_weight=5"]}
  - {name: proxy80, methods: [haco], set: ["systems.base.params.proxy_weight=80"]}
  - {name: lr1e-4, methods: [hg_dagger], set: ["systems.learner.params.actor_learning_rate=1e-4"]}
  - {name: lr1e-3, methods: [hg_dagger], set: ["systems.learner.params.actor_learning_rate=1e-3"]}
