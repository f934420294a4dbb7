# resolved from /work/runs/frozen-d5e79b3/baseline_sweep.yaml
description: "Press Bell: each method's key setting at 3 values, seeds 0 and 1 (the tuning budget)"
tasks: [press_bell]
methods: [ohp_rl, hil_serl, silri, pvp_star, haco, hg_dagger]
operators: []
seeds: [0, 1]
steps: 15000
eval_episodes: 50
eval_seed: 4242
demos: 20
variants:
  - name: own
    set: []
    methods: []
  - name: lambda5
    set: [systems.guided.params.lambda_pref=5]
    methods: [ohp_rl]
  - name: lambda80
    set: [systems.guided.params.lambda_pref=80]
    methods: [ohp_rl]
  - name: ent-2
    set: [systems.base.params.target_entropy_per_dimension=-2]
    methods: [hil_serl]
  - name: ent0
    set: [systems.base.params.target_entropy_per_dimension=0]
    methods: [hil_serl]
  - name: margin0.08
    set: [systems.multiplier.params.margin=0.08]
    methods: [silri]
  - name: margin0.5
    set: [systems.multiplier.params.margin=0.5]
    methods: [silri]
  - name: bound0.03
    set: [systems.base.params.alignment_bound=0.03]
    methods: [pvp_star]
  - name: bound1
    set: [systems.base.params.alignment_bound=1.0]
    methods: [pvp_star]
  - name: proxy5
    set: [systems.base.params.proxy_weight=5]
    methods: [haco]
  - name: proxy80
    set: [systems.base.params.proxy_weight=80]
    methods: [haco]
  - name: lr1e-4
    set: [systems.learner.params.actor_learning_rate=1e-4]
    methods: [hg_dagger]
  - name: lr1e-3
    set: [systems.learner.params.actor_learning_rate=1e-3]
    methods: [hg_dagger]
overrides:
  []
