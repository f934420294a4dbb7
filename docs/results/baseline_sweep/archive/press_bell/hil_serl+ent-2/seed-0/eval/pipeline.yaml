# Resolved by ohprl from /work/runs/baseline_sweep/press_bell/hil_serl+ent-2/seed-0/train/pipeline.yaml.
# Mode 'evaluate' is applied.
# Every parameter is written out; running this file alone repeats the run.
description: OHP-RL on Press Bell, simulated operator
task: press_bell
method: hil_serl
resolved: true
run:
  entities: 1
  ticks: 15000
  episodes: 50
  seed: 4242
  executor: serial
  workers: 1
  policy: learned
  training: sync
  updates_per_step: 2
  steps_per_second: 0.0
  checkpoint_every: 5000
policies:
  expert:
    type: press_bell_expert
    params:
      hover_height: 0.16
      press_depth: 0.012
      align_tolerance: 0.006
      gain: 0.6
      action_noise: 0.0
      wrong_offset: 0.035
      wrong_depth: 0.044
      output: policy
  learned:
    type: learned_policy
    params:
      mode: mean
      sigma: 0.05
systems:
  - name: joints
    type: joint_state_sensor
    phase: observe
    period: 1
    exclusive: false
  - name: tcp
    type: tcp_sensor
    phase: observe
    period: 1
    exclusive: false
  - name: wrench
    type: flange_wrench_sensor
    phase: observe
    period: 1
    exclusive: false
  - name: gripper
    type: gripper_sensor
    phase: observe
    period: 1
    exclusive: false
  - name: observation
    type: observation_builder
    phase: observe
    period: 1
    exclusive: false
    params:
      features: [tcp_position, flange_force, object0_position, object0_orientation, object1_from_tcp]
      scales: [1.0, 0.05, 1.0, 1.0, 10.0]
  - name: arbiter
    type: intervention_arbiter
    phase: arbitrate
    period: 1
    exclusive: false
    params:
      max_position_step: 0.05
      max_rotation_step: 0.3
      workspace_low: [0.25, -0.35, 0.005]
      workspace_high: [0.8, 0.35, 0.5]
      operator: false
      orientation: fixed
      gripper: closed
      gripper_hold_band: 0.0
  - name: controller
    type: cartesian_impedance
    phase: act
    period: 1
    exclusive: false
    params:
      kp_position: 200.0
      kp_rotation: 200.0
      damping_ratio: 1.0
      null_kp: 0.5
      posture: [0.0, -0.785, 0.0, -2.35, 0.0, 1.57, 0.785]
      torque_scale: 1.0
      workspace_low: [0.25, -0.35, 0.005]
      workspace_high: [0.8, 0.35, 0.5]
      max_position_step: 0.05
      max_rotation_step: 0.3
  - name: physics
    type: mujoco_physics
    phase: act
    period: 1
    exclusive: false
    params:
      scene: tasks/press_bell.xml
      timestep: 0.002
      control_dt: 0.1
      table_geom: table
      fail_on_overflow: true
  - name: log
    type: episode_log
    phase: record
    period: 1
    exclusive: false
    params:
      reserve: 10000
      task_events: true
      interventions: false
      reward_classifier: false
  - name: ray_scene
    type: ray_scene
    phase: sense
    period: 1
    exclusive: false
    params:
      handled_bodies: []
      segments: 64
  - name: depth_camera
    type: depth_camera
    phase: sense
    period: 1
    exclusive: false
    after: [ray_scene]
    params:
      cameras:
        - name: wrist
          width: 24
          height: 18
        - name: front
          width: 32
          height: 24
      max_range: 1.5
      period: 10
  - name: workspace_map
    type: workspace_map
    phase: sense
    period: 1
    exclusive: false
    after: [depth_camera]
    params:
      resolution: 0.01
      bounds_low: [0.2, -0.45, -0.02]
      bounds_high: [0.9, 0.45, 0.5]
      max_range: 1.5
      inflation: 0.01
      carve_depth: 0.2
      update_period: 10
      keep_out:
        - name: bell_side_band
          body: bell
          shape: cylinder
          offset: [0.0, 0.0, 0.0]
          half_extents: [0.0, 0.0, 0.0]
          radius: 0.085
          inner_radius: 0.0
          z_low: 0.0
          z_high: 0.088
      allowed:
        - name: press_corridor
          body: bell
          shape: cylinder
          offset: [0.0, 0.0, 0.0]
          half_extents: [0.0, 0.0, 0.0]
          radius: 0.05
          inner_radius: 0.0
          z_low: -0.03
          z_high: 0.5
  - name: unsafe_check
    type: unsafe_check
    phase: decide
    period: 1
    exclusive: false
    after: [policy]
    params:
      gripper_points: [0.0, 0.04, 0.08]
      gripper_radii: [0.015, 0.03, 0.04]
      horizon: 3
      max_clearance: 0.2
  - name: objects
    type: body_state_sensor
    phase: observe
    period: 1
    exclusive: false
    before: [observation]
    params:
      bodies: [bell, bell_button]
  - name: judge
    type: press_bell_judge
    phase: judge
    period: 1
    exclusive: false
    params:
      success_travel: 0.008
      max_tilt_deg: 25.0
      max_displacement: 0.03
      max_table_force: 40.0
      time_limit_s: 10.0
  - name: reset
    type: press_bell_reset
    phase: record
    period: 1
    exclusive: false
    params:
      x_range: [0.45, 0.6]
      y_range: [-0.15, 0.15]
      arm_jitter: 0.02
  - name: learner
    type: learner_setup
    phase: update
    period: 1
    exclusive: false
    params:
      observation_size: 0
      action_size: 0
      hidden: [256, 256]
      layer_norm: true
      critics: 2
      actor_learning_rate: 3e-04
      critic_learning_rate: 3e-04
      gate_learning_rate: 3e-04
      temperature_learning_rate: 3e-04
      initial_temperature: 0.01
      gradient_clip_norm: 0.0
      seed: 0
      batch_blocks: 2
modes:
  demonstrate:
    run:
      policy: expert
    systems:
      - name: demonstrations
        type: demonstration_recorder
        params:
          episodes: 20
    extends:
      - evaluate
  evaluate:
    policies:
      learned:
        params:
          mode: mean
    systems:
      - name: operator
        enabled: false
      - name: reference
        enabled: false
      - name: recorder
        enabled: false
      - name: buffers
        enabled: false
      - name: sample
        enabled: false
      - name: base
        enabled: false
      - name: online_gate
        enabled: false
      - name: preference_gate
        enabled: false
      - name: guided
        enabled: false
      - name: actor_step
        enabled: false
      - name: publish
        enabled: false
      - name: learner_log
        enabled: false
      - name: arbiter
        params:
          operator: false
      - name: log
        params:
          interventions: false
  operator_alone:
    extends:
      - evaluate
    run:
      policy: expert
    systems:
      - name: operator
        enabled: true
        params:
          drive: true
      - name: reference
        enabled: true
      - name: arbiter
        params:
          operator: true
      - name: log
        params:
          interventions: true
