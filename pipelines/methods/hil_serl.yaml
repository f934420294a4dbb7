# HIL-SERL (Luo et al. 2024; ../shared/notes/baselines.md §1) at its authors' settings
# (rail-berkeley/hil-serl@5d02aed; ../shared/notes/baseline-audit.md §2): SAC with RLPD's 1:1
# batches, a person's corrections stored in both buffers, critic:actor 2, the ensemble's mean in
# the actor; no gate, no preference term. Its own SAC: target entropy -|A|/2, i.e. -0.5 per
# dimension (serl_launcher/agents/continuous/sac.py:414-415), no entropy in the backup
# (serl_launcher/utils/launcher.py:85), and an episode its environment ends is terminal, the time
# limit included (serl_robot_infra/franka_env/envs/franka_env.py:236; masks = 1 - done in its
# training loop; here also the judge's failures). Its evaluation samples the policy
# (examples/train_rlpd.py:88-92): `ohprl eval --sample`. hil_serl_shared.yaml is the same rule
# on OHP-RL's SAC settings.
description: "HIL-SERL at its authors' SAC settings (target entropy -0.5/dim, no entropy backup, failures and time limits terminal): SAC on 128 online + 128 D_p rows, interventions in both buffers"
systems:
  - {name: recorder, params: {takeovers_online: true, failures_terminal: true,
                              truncation_terminal: true}}
  - {name: base, params: {target_entropy_per_dimension: -0.5, backup_entropy: false}}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
