# Push Ball: push a rolling ball into a goal zone without losing it off the table.
task: push_ball
include: [../base/arm.yaml, ../base/safety.yaml]
description: "Push Ball with the scripted expert"
policies:
  expert:
    type: push_ball_expert
    params: {travel_height: 0.11, push_height: 0.03, standoff: 0.03, push_gain: 0.35, gain: 0.6}
systems:
  - name: physics
    params: {scene: tasks/push_ball.xml}
  - name: objects           # declared after the base's observation, so order it explicitly
    type: body_state_sensor
    before: [observation]
    params: {bodies: [ball]}
  - name: observation
    params:
      features: [tcp_position, flange_force, object0_position, object0_linear_velocity,
                 goal_position, object0_from_tcp, goal_from_tcp]
      scales: [1, 0.05, 1, 1, 1, 10, 10]   # as in press_bell.yaml
  - name: arbiter           # no turn or grasp in this task: the arbiter holds both
    # the floor 2 cm up (the base's is 5 mm; the expert pushes at 3 cm): pressed into the table,
    # the closed fingers ended 14 of 27 failed evaluations on the table-force limit, and a policy
    # trained with this floor evaluates at 76% against 46% (docs/training-notes.md)
    params: {orientation: fixed, gripper: closed, workspace_low: [0.25, -0.35, 0.02]}
  - name: judge
    type: push_ball_judge
    params: {max_table_force: 40.0, time_limit_s: 10.0}
  - name: reset
    type: push_ball_reset
    params:
      ball_x_range: [0.42, 0.55]
      ball_y_range: [-0.12, 0.12]
      goal_distance: [0.12, 0.22]
      goal_x_range: [0.35, 0.68]
      goal_y_range: [-0.25, 0.25]
      arm_jitter: 0.02
  - name: ray_scene
    params: {handled_bodies: [ball]}   # pushed on purpose: not an obstacle
  - name: workspace_map
    params:
      # the push runs on the table: its surface is the work surface, not an obstacle, so the
      # map starts 1.2 cm above it
      bounds_low: [0.2, -0.45, 0.012]
      # pushing toward the table's far and side edges loses the ball: keep out of their last
      # few centimetres the arm can reach (the goals lie inside x < 0.73, |y| < 0.3)
      keep_out:
        - {name: table_far_edge, shape: box, offset: [0.83, 0.0, 0.05],
           half_extents: [0.07, 0.45, 0.07]}
        - {name: table_left_edge, shape: box, offset: [0.5, 0.39, 0.05],
           half_extents: [0.4, 0.06, 0.07]}
        - {name: table_right_edge, shape: box, offset: [0.5, -0.39, 0.05],
           half_extents: [0.4, 0.06, 0.07]}
