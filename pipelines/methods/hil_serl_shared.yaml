# HIL-SERL on OHP-RL's SAC settings (the shared form, kept beside hil_serl.yaml's authors'
# settings so that both can run on the same seeds: docs/methods.md): SAC with RLPD's 1:1
# batches, a person's corrections stored in both buffers, critic:actor 2, the ensemble's mean in
# the actor; no gate, no preference term; the shared target entropy (-2 per dimension) and the
# entropy in the backup, as every method had them until issue 35.
description: "HIL-SERL on OHP-RL's shared SAC settings (target entropy -2/dim, entropy backup): SAC on 128 online + 128 D_p rows, interventions in both buffers"
systems:
  - {name: recorder, params: {takeovers_online: true}}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
