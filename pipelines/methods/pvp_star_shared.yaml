# PVP* on OHP-RL's shared learner settings (kept beside pvp_star.yaml's authors' settings so
# that both can run on the same seeds: docs/methods.md): the alignment averaged over the onset
# rows, gamma 0.97, Adam 3e-4, target entropy -2/dim with the entropy backup, 128 + 128 batches,
# 2 iterations of 2 critic steps per environment step. PVP* (the OHP-RL paper's variant of PVP, Peng et al. 2023; baselines.md §5): the environment
# reward kept; (Q(s,a_p) - 0.1)^2 + (Q(s,a_w) + 0.1)^2 on the first row of each intervention
# segment, beside the TD loss; the actor as SAC's.
description: "PVP* on the shared learner settings: SAC with the value alignment (Q(s,a_p) - 0.1)^2 + (Q(s,a_w) + 0.1)^2 on takeover onsets"
systems:
  - {name: learner_log, params: {terms: pvp}}   # its own terms in learner.csv
  - name: base
    params: {alignment_weight: 1.0, alignment_bound: 0.1}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
