# PVP* (the OHP-RL paper's variant of PVP, Peng et al. 2023; baselines.md §5): the environment
# reward kept; (Q(s,a_p) - 0.1)^2 + (Q(s,a_w) + 0.1)^2 on the first row of each intervention
# segment, beside the TD loss; the actor as SAC's.
description: "PVP*: SAC with the value alignment (Q(s,a_p) - 0.1)^2 + (Q(s,a_w) + 0.1)^2 on takeover onsets"
systems:
  - {name: learner_log, params: {terms: pvp}}   # its own terms in learner.csv
  - name: base
    params: {alignment_weight: 1.0, alignment_bound: 0.1}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
