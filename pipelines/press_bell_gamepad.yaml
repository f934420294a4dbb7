# OHP-RL on Press Bell with you as the operator, holding a gamepad (README, "Taking over
# yourself"): `ohprl train pipelines/press_bell_gamepad.yaml --view`. Pull the right trigger to
# take over, release it to hand back; the pad is the first one Linux evdev offers (the
# `device` parameter names another). Real time, as pipelines/press_bell_keyboard.yaml.
include: press_bell.yaml
description: "OHP-RL on Press Bell, a person with a gamepad"
run:
  training: async
  steps_per_second: 10
  ticks: 3000
systems:
  - {name: operator, enabled: false}
  - name: gamepad
    type: gamepad_operator
    params: {device: auto, deadzone: 0.1, axis_map: ["+y", "+x", "-yaw", "-z"]}
modes:
  evaluate:
    systems:
      - {name: gamepad, enabled: false}
