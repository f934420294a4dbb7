# OHP-RL on Move Sand Bag with the simulated operator: the task file and the shared OHP-RL
# training file, with the task's expert as the operator's reference (its corrections).
include: [tasks/move_sandbag.yaml, base/ohp.yaml]
description: "OHP-RL on Move Sand Bag, simulated operator"
systems:
  - name: reference
    type: move_sandbag_expert
    params: {output: reference, travel_height: 0.16, grasp_height: 0.028, place_height: 0.1,
             close_steps: 5, release_steps: 4, tolerance: 0.008, gain: 0.6}
  - name: operator
    # the gripper is the policy's here: a person does not let go of a takeover while the policy
    # would open the fingers on the bag (or close them on nothing)
    # The bag coming 1 cm closer to the bin across the table counts as progress, on the expert's
    # line or off it (seeds 0-2, then without the entropy backup: 84%, 68%, 82% against 60%, 76%,
    # 64% without, the operator's share a quarter of what it was; docs/training-notes.md)
    params: {gripper_agreement: 0.5, stall_progress: 0.01}
  - name: arbiter
    # the gripper fully open or fully closed (the command's opening above 0.5 opens), as
    # HIL-SERL's discrete gripper for grasping tasks: a hesitant mean no longer gives a weak grip
    # or a half-open hand over the bin (seeds 0-2, then without the entropy backup: 82%, 84%, 82%
    # against 84%, 68%, 82% with the continuous opening; docs/training-notes.md)
    params: {gripper: binary}
# The critic's backup keeps its entropy term here too, as on every task (the shared learner's
# setting): with the operator's progress rule and the binary gripper above, seeds 0-2 evaluate at
# 92%, 94%, 100% with it against 82%, 84%, 82% without (docs/training-notes.md); it was off here
# when, before them, it gave 0%.
