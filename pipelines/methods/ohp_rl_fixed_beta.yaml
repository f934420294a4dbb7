# The paper's Fixed-beta ablation (Table II): beta = 0.5 on every state, no gate at all.
description: "OHP-RL, Fixed beta: the preference term weighted 0.5 everywhere; no gate"
systems:
  - {name: online_gate, enabled: false}
  - {name: preference_gate, enabled: false}
  - {name: guided, params: {fixed_beta: 0.5}}
