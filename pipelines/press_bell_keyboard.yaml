# OHP-RL on Press Bell with you as the operator, at the viewer window's keyboard (README, "Taking
# over yourself"): `ohprl train pipelines/press_bell_keyboard.yaml --view`. Hold a motion key to
# take over, let go to hand back; each takeover becomes preference tuples as the simulated
# operator's do. The arm acts in real time (10 steps a second, the control rate) so that a person
# can follow it, while the learner runs beside it on its own thread (async, as on a real arm).
include: press_bell.yaml
description: "OHP-RL on Press Bell, a person at the keyboard"
run:
  training: async
  steps_per_second: 10
  ticks: 3000                # five minutes of your time
systems:
  - {name: operator, enabled: false}
  - name: keyboard
    type: keyboard_operator
    params: {position_step: 0.02, rotation_step: 0.1}
modes:
  evaluate:
    systems:
      - {name: keyboard, enabled: false}
