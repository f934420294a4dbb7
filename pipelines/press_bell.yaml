# OHP-RL on Press Bell with the simulated operator (the paper's main setting: trajectory
# corrections, a takeover when the arm heads for the bell's side).
include: [tasks/press_bell.yaml, base/ohp.yaml]
description: "OHP-RL on Press Bell, simulated operator"
systems:
  - name: reference         # the operator's corrections come from the scripted expert
    type: press_bell_expert
    params: {output: reference, hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006,
             gain: 0.6}
