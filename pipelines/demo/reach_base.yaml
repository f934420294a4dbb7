# Point-mass reaching: the smallest complete actor tick (sense, decide, act, judge, record).
# Variants include this file and override a few keys; see reach.yaml and reach_noisy.yaml.
description: "2-D point masses driven to random targets by a noisy PD policy"
run:
  entities: 16
  ticks: 4000
  seed: 1
  executor: tbb
  workers: 2
systems:
  - name: observe
    type: reach_observe
  - name: policy
    type: pd_policy
    params: {kp: 6.0, kd: 4.0, max_accel: 2.0, noise_std: 0.1}
  - name: dynamics
    type: point_mass_dynamics
    params: {dt: 0.05, damping: 0.1, arena_half_size: 1.0}
  - name: judge
    type: reach_judge
    params: {tolerance: 0.05, max_speed: 0.1, time_limit: 200}
  - name: log
    type: episode_log
  - name: reset
    type: reach_reset
    params: {spawn_half_size: 0.8, min_distance: 0.3}
