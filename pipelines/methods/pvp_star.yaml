# PVP* (the OHP-RL paper's variant of PVP, Peng et al. 2023; baselines.md §5). The paper decides
# the labels: the environment reward kept, (Q(s,a_p) - 0.1)^2 + (Q(s,a_w) + 0.1)^2 on the first
# row of each intervention segment only, beside the TD loss (ohp-rl.tex:389). PVP's code
# (metadriverse/pvp@cace7d1) decides the rest: the alignment averaged over the whole batch with
# weight 1 (pvp/pvp_td3.py:103-119: its squares' mean times the batch's takeover fraction), gamma
# 0.99, Adam 1e-4, batches of 64 + 64, one update per environment step
# (pvp/experiments/metadrive/train_pvp_metadrive.py:75-83). PVP's TD3 actor has no entropy and
# the paper gives PVP* SAC's actor without its settings: those are HIL-SERL's (target entropy
# -0.5/dim, no entropy in the backup). pvp_star_shared.yaml is PVP* on OHP-RL's shared settings.
description: "PVP* at PVP's code settings: SAC with the value alignment (Q(s,a_p) - 0.1)^2 + (Q(s,a_w) + 0.1)^2 on takeover onsets, averaged over the batch; Adam 1e-4, gamma 0.99, 64 + 64, one update per step"
run:
  updates_per_step: 1
systems:
  - name: learner
    params: {actor_learning_rate: 1.0e-4, critic_learning_rate: 1.0e-4,
             temperature_learning_rate: 1.0e-4}
  - {name: sample, params: {batch_size: 128, batches: 1}}
  - {name: learner_log, params: {terms: pvp}}   # its own terms in learner.csv
  - name: base
    params: {alignment_weight: 1.0, alignment_bound: 0.1, alignment_mean: batch, gamma: 0.99,
             target_entropy_per_dimension: -0.5, backup_entropy: false}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
