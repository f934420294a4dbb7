# The paper's Off-target ablation (Table II): the gate's target on D_p is 0.5, whatever the
# critics say (it still goes toward 0 on D_online).
description: "OHP-RL, Off-target: the preference gate's target 0.5 instead of sigma of the advantage"
systems:
  - {name: preference_gate, params: {target: constant, constant_target: 0.5}}
