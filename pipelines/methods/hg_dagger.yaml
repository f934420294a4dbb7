# HG-DAgger (Kelly et al. 2019; baselines.md §3): behaviour cloning of the person's actions on
# D_p alone (demonstrations and interventions), no critic, no gate; the novice acts with its
# mean (the paper's deterministic novice, and HACO's code's).
description: "HG-DAgger: the actor's mean cloned onto a_p on D_p only; no critic; the novice acts with its mean"
policies:
  learned: {params: {mode: mean}}
systems:
  - {name: sample, params: {online_fraction: 0.0}}
  - {name: base, enabled: false}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
  - {name: clone, type: bc_actor_update, before: [actor_step]}
modes:
  evaluate:
    systems:
      - {name: clone, enabled: false}
