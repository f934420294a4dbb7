# OHP-RL on Push Ball with the simulated operator: the task file and the shared OHP-RL training
# file, with the task's expert as the operator's reference (its corrections).
include: [tasks/push_ball.yaml, base/ohp.yaml]
description: "OHP-RL on Push Ball, simulated operator"
systems:
  - name: reference
    type: push_ball_expert
    params: {output: reference, travel_height: 0.11, push_height: 0.03, standoff: 0.03,
             push_gain: 0.35, gain: 0.6}
  - name: operator
    # the expert's push aims a few centimetres ahead of the ball, so its remaining move stays the
    # same while the arm pushes well: travelling 1 cm its way counts as progress too
    # (docs/performance.md, "Settings chosen by measurement"); so does the ball coming 1 cm
    # closer to the goal, on the expert's line or off it (seeds 0-2: 96%, 92%, 92% against 76%,
    # 74%, 68% without; docs/training-notes.md)
    params: {stall_travel: 0.01, stall_progress: 0.01}
