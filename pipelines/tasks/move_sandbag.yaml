# Move Sand Bag: grasp a deformable bag and put it down inside a bin.
task: move_sandbag
include: [../base/arm.yaml, ../base/safety.yaml]
description: "Move Sand Bag with the scripted expert"
policies:
  expert:
    type: move_sandbag_expert
    params: {travel_height: 0.16, grasp_height: 0.028, place_height: 0.1, close_steps: 5,
             release_steps: 4, tolerance: 0.008, gain: 0.6}
systems:
  - name: physics
    params: {scene: tasks/move_sandbag.xml}
  - name: objects           # declared after the base's observation, so order it explicitly
    type: body_state_sensor
    before: [observation]
    params: {bodies: [sandbag]}
  - name: observation
    params:
      # the grasp needs the tool's turn and the fingers' opening too
      features: [tcp_position, tcp_orientation, gripper_width, flange_force, object0_position,
                 object0_orientation, goal_position, object0_from_tcp, goal_from_tcp]
      scales: [1, 1, 1, 0.05, 1, 1, 1, 10, 10]   # as in press_bell.yaml
  - name: arbiter
    # the grasp lines up with the bag by a turn about the vertical, the expert's only turn; roll
    # and pitch are held pointing down (HIL-SERL bounds the orientation per task): a tilted hand
    # at grasp height meets the table
    params: {orientation: yaw}
  - name: judge
    type: move_sandbag_judge
    params: {lift_height: 0.08, rest_height: 0.05, rest_speed: 0.05, max_table_force: 60.0,
             time_limit_s: 15.0}
  - name: reset
    type: move_sandbag_reset
    params:
      bag_x_range: [0.42, 0.58]
      bag_y_range: [-0.2, -0.06]
      bag_yaw_range: [-0.4, 0.4]
      bin_x_range: [0.45, 0.6]
      bin_y_range: [0.14, 0.24]
      arm_jitter: 0.02
  - name: ray_scene
    params: {handled_bodies: [sandbag]}   # grasped and carried: not an obstacle
  - name: workspace_map
    params:
      # the grasp runs on the table: its surface is the work surface, not an obstacle, so the
      # map starts 1.2 cm above it
      bounds_low: [0.2, -0.45, 0.012]
      # the bin's walls, 2 cm thicker on each side and 1 cm higher: the bag goes in from above
      keep_out:
        - {name: bin_wall_xn, body: bin, shape: box, offset: [-0.105, 0.0, 0.03],
           half_extents: [0.025, 0.115, 0.03]}
        - {name: bin_wall_xp, body: bin, shape: box, offset: [0.105, 0.0, 0.03],
           half_extents: [0.025, 0.115, 0.03]}
        - {name: bin_wall_yn, body: bin, shape: box, offset: [0.0, -0.095, 0.03],
           half_extents: [0.13, 0.025, 0.03]}
        - {name: bin_wall_yp, body: bin, shape: box, offset: [0.0, 0.095, 0.03],
           half_extents: [0.13, 0.025, 0.03]}
