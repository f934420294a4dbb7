# HIL-SERL (Luo et al. 2024; ../shared/notes/baselines.md §1): SAC with RLPD's 1:1 batches, a
# person's corrections stored in both buffers, critic:actor 2, the ensemble's mean in the actor;
# no gate, no preference term. The entropy backup stays as for every method (docs/methods.md).
description: "HIL-SERL: SAC on 128 online + 128 D_p rows, interventions in both buffers, no gate"
systems:
  - {name: recorder, params: {takeovers_online: true}}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
