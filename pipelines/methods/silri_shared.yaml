# SiLRI on the shared data settings (kept beside silri.yaml's authors' settings so that both can
# run on the same seeds: docs/methods.md): interventions in D_p only, only success terminal.
# SiLRI (Zhao et al.; baselines.md §2): an imitation actor pi_E fitted to D_p, a state-wise
# multiplier lambda(s), the Lagrangian actor loss over the mixed batch, a fixed-sigma actor with
# a target actor, the critic backing up from the target actor's mean + 0.05 noise, no entropy.
description: "SiLRI on the shared data settings (interventions in D_p only, only success terminal): pi_E by log-likelihood on D_p, a state-wise multiplier, the Lagrangian actor; fixed-sigma acting"
policies:
  learned: {params: {mode: fixed_sigma, sigma: 0.05}}
systems:
  - {name: learner_log, params: {terms: silri}}   # its own terms in learner.csv
  - name: base
    params: {actor_term: false, backup: target_actor, backup_sigma: 0.05, backup_entropy: false}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
  - name: imitation            # 500 steps at first, 50 after every 50 new D_p rows
    type: imitation_update
    before: [base]
    params: {pretrain_steps: 500, every: 50, steps: 50, batch_size: 256}
  - {name: lagrangian_actor, type: lagrangian_actor_update, before: [actor_step]}
  - {name: multiplier, type: multiplier_update, params: {learning_rate: 3.0e-6, margin: 0.2}}
  - {name: target_actor, type: target_actor_update, params: {tau: 0.005}}
modes:
  evaluate:
    systems:
      - {name: imitation, enabled: false}
      - {name: lagrangian_actor, enabled: false}
      - {name: multiplier, enabled: false}
      - {name: target_actor, enabled: false}
