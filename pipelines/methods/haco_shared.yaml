# HACO on OHP-RL's shared learner settings (kept beside haco.yaml's authors' settings so that
# both can run on the same seeds: docs/methods.md): gamma 0.97, Adam 3e-4, target entropy -2/dim
# from alpha 0.01, 128 + 128 batches, 2 iterations of 2 critic steps per environment step, only
# success terminal. HACO (Li et al. 2022; baselines.md §4): no environment reward; the proxy value term
# -c_p mean I (Q(s,a_p) - Q(s,a_w)) with c_p 10; a twin cost critic on the policy's action with
# cost 1 - cos(a_w, a_p) on each takeover's first step; + min Qc and the critics' min in the
# actor's term.
description: "HACO on the shared learner settings: rewards zeroed, the proxy value term (c_p 10), a cost critic on takeover onsets, + min Qc in the actor"
systems:
  - {name: learner_log, params: {terms: haco}}   # its own terms in learner.csv
  - name: base
    params: {reward_scale: 0.0, proxy_weight: 10.0, actor_q: min}
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, enabled: false}
  - {name: cost_critic, type: cost_critic_update, after: [base], params: {gamma: 0.97, tau: 0.005}}
  - {name: cost_actor, type: cost_actor_update, after: [cost_critic], before: [actor_step]}
modes:
  evaluate:
    systems:
      - {name: cost_critic, enabled: false}
      - {name: cost_actor, enabled: false}
