# SiLRI (Zhao et al.; baselines.md §2): an imitation actor pi_E fitted to D_p, a state-wise
# multiplier lambda(s), the Lagrangian actor loss over the mixed batch, a fixed-sigma actor with
# a target actor, the critic backing up from the target actor's mean + 0.05 noise, no entropy.
# As its authors' code (nuomizai/HIL-RL@f219dfd learner.py:1635-1640, actor.py:431;
# ../shared/notes/baseline-audit.md §2): every transition, interventions included, goes to the
# online buffer (and interventions to the offline one too), d = terminated (the judge's
# failures terminal; truncation bootstraps), the actor pretrained beside pi_E in the first 500
# steps by likelihood under N(mu, 0.05^2) with the target actor copied after (learner.py:932-980),
# and every network's gradient clipped to norm 40 (learner.py:584, 714, 737, 968).
# silri_shared.yaml keeps the shared data settings, without the pretraining and the clipping.
description: "SiLRI: pi_E and the actor pretrained on D_p, a state-wise multiplier, the Lagrangian actor; fixed-sigma acting; interventions online too, failures terminal, gradients clipped at 40"
policies:
  learned: {params: {mode: fixed_sigma, sigma: 0.05}}
systems:
  - {name: learner, params: {gradient_clip_norm: 40.0}}
  - {name: learner_log, params: {terms: silri}}   # its own terms in learner.csv
  - {name: recorder, params: {takeovers_online: true, failures_terminal: true}}
  - name: base
    params: {actor_term: false, backup: target_actor, backup_sigma: 0.05, backup_entropy: false}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
  - name: imitation            # 500 steps at first, 50 after every 50 new D_p rows
    type: imitation_update
    before: [base]
    params: {pretrain_steps: 500, every: 50, steps: 50, batch_size: 256, pretrain_actor: true,
             actor_sigma: 0.05}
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
