# What every arm task shares: sensors, the arbiter's hard limits, the Cartesian impedance
# controller, MuJoCo physics at 2 ms with 10 Hz control, the observation vector and the episode
# log. A task file includes this, sets physics.params.scene, adds its objects' sensor and
# observation features, its judge, reset and policies.
run:
  entities: 1
  ticks: 1000
  seed: 0
  executor: serial
  workers: 1
systems:
  - {name: joints, type: joint_state_sensor}
  - {name: tcp, type: tcp_sensor}
  - {name: wrench, type: flange_wrench_sensor}
  - {name: gripper, type: gripper_sensor}
  - name: observation
    type: observation_builder
    params:
      features: [tcp_position, tcp_orientation, tcp_linear_velocity, tcp_angular_velocity,
                 gripper_width, flange_force]
  - name: arbiter
    type: intervention_arbiter
    params: {max_position_step: 0.05, max_rotation_step: 0.3, workspace_low: [0.25, -0.35, 0.005],
             workspace_high: [0.8, 0.35, 0.5]}
  - name: controller
    type: cartesian_impedance
    params:
      kp_position: 200.0
      kp_rotation: 200.0
      damping_ratio: 1.0
      null_kp: 0.5
      workspace_low: [0.25, -0.35, 0.005]
      workspace_high: [0.8, 0.35, 0.5]
  - name: physics
    type: mujoco_physics
    params: {scene: tasks/reach.xml, timestep: 0.002, control_dt: 0.1}
  - {name: log, type: episode_log, params: {task_events: true}}
modes:
  # `ohprl demos` (and `ohprl train`, to prefill D_p): the task's scripted expert acts and the
  # recorder keeps its successful episodes (systems/learn/demonstration_recorder.h)
  demonstrate:
    run: {policy: expert}
    systems:
      - {name: demonstrations, type: demonstration_recorder, params: {episodes: 20}}
