# HACO (Li et al. 2022; baselines.md §4) at its authors' settings (decisionforce/HACO@16aa2b3;
# ../shared/notes/baseline-audit.md §2): no environment reward; the proxy value term
# -c_p mean I (Q(s,a_p) - Q(s,a_w)) with c_p 10 beside 1/2 MSE (haco/algo/haco/haco.py:199-256),
# i.e. 20 beside this learner's full MSE; a twin cost critic on the policy's action with cost
# 1 - cos(a_w, a_p) on each takeover's first step (haco/utils/human_in_the_loop_env.py:58);
# + min Qc and the critics' min in the actor's term (haco.py:279-280). Its learner
# (haco/run_main_exp/train_haco.py, RLlib's SAC defaults): one uniform buffer (here D_online and
# D_p drawn in proportion to their sizes), batches of 1024, Adam 1e-4 everywhere, gamma 0.99,
# target entropy -|A| from alpha 1, the entropy in the backup, about one update per environment
# step; a crash ends its episode (here the judge's failures terminal). haco_shared.yaml is HACO
# on OHP-RL's shared learner settings.
description: "HACO at its authors' settings: rewards zeroed, the proxy value term (c_p 10 on 1/2 MSE), a cost critic on takeover onsets, + min Qc in the actor; one uniform buffer, batch 1024, Adam 1e-4, gamma 0.99, one update per step"
run:
  updates_per_step: 1
systems:
  - name: learner
    params: {actor_learning_rate: 1.0e-4, critic_learning_rate: 1.0e-4,
             temperature_learning_rate: 1.0e-4, initial_temperature: 1.0}
  - {name: sample, params: {batch_size: 1024, batches: 1, mix: uniform}}
  - {name: recorder, params: {failures_terminal: true}}
  - {name: learner_log, params: {terms: haco}}   # its own terms in learner.csv
  - name: base
    params: {reward_scale: 0.0, proxy_weight: 20.0, actor_q: min, gamma: 0.99,
             target_entropy_per_dimension: -1.0, backup_entropy: true}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
  - {name: cost_critic, type: cost_critic_update, after: [base], params: {gamma: 0.99, tau: 0.005}}
  - {name: cost_actor, type: cost_actor_update, after: [cost_critic], before: [actor_step]}
modes:
  evaluate:
    systems:
      - {name: cost_critic, enabled: false}
      - {name: cost_actor, enabled: false}
