# Press Bell: press the bell's button from above without tipping or pushing the bell.
task: press_bell
include: [../base/arm.yaml, ../base/safety.yaml]
description: "Press Bell with the scripted expert"
policies:
  expert:
    type: press_bell_expert
    params: {hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006, gain: 0.6}
systems:
  - name: physics
    params: {scene: tasks/press_bell.xml}
  - name: objects           # declared after the base's observation, so order it explicitly
    type: body_state_sensor
    before: [observation]
    params: {bodies: [bell, bell_button]}
  - name: observation
    params:
      # what the press needs: where the gripper is and what it feels, the bell's pose (tipping),
      # the button as seen from the gripper; the orientation is held by the arbiter, and no
      # velocities (docs/performance.md, "Settings chosen by measurement")
      features: [tcp_position, flange_force, object0_position, object0_orientation,
                 object1_from_tcp]
      # the force in newtons to the positions' range; the button as seen from the gripper in
      # decimetres, so that the centimetres that decide the press are not lost in the first layer
      scales: [1, 0.05, 1, 1, 10]
  - name: arbiter           # no turn or grasp in this task: the arbiter holds both
    params: {orientation: fixed, gripper: closed}
  - name: judge
    type: press_bell_judge
    params: {success_travel: 0.008, max_tilt_deg: 25.0, max_displacement: 0.03, time_limit_s: 10.0}
  - name: reset
    type: press_bell_reset
    params: {x_range: [0.45, 0.6], y_range: [-0.15, 0.15], arm_jitter: 0.02}
  - name: workspace_map
    params:
      # approaching the bell from the side is unsafe (the paper's Press Bell intervention): a
      # 4 cm band around it up to 1 cm over its button; from above, a column of 5 cm radius on
      # the bell's axis stays allowed all the way down, through the table under it (the press is
      # the contact the task needs, and a downward motion predicted past the button ends there)
      keep_out:
        - {name: bell_side_band, body: bell, shape: cylinder, radius: 0.085, inner_radius: 0.0,
           z_low: 0.0, z_high: 0.088}
      allowed:
        - {name: press_corridor, body: bell, shape: cylinder, radius: 0.05, z_low: -0.03,
           z_high: 0.5}
