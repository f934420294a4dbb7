# Workspace safety from the scene's geometry: Embree depth scans from the wrist and front cameras
# build an OctoMap occupancy map at every reset, updated every 10 ticks (1 s); the unsafe region is that
# occupancy inflated by 1 cm plus the task's keep-out volumes, minus its allowed volumes; the
# unsafe check sweeps the gripper along the proposed motion for 3 steps against it. A task file
# includes this after arm.yaml and sets workspace_map's keep_out and allowed, and ray_scene's
# handled_bodies (objects the gripper moves on purpose, which are not obstacles).
systems:
  - name: ray_scene
    type: ray_scene
    params: {handled_bodies: [], segments: 64}
  - name: depth_camera
    type: depth_camera
    after: [ray_scene]
    params:
      cameras: [{name: wrist, width: 24, height: 18}, {name: front, width: 32, height: 24}]
      max_range: 1.5
      period: 10
  - name: workspace_map
    type: workspace_map
    after: [depth_camera]
    params:
      resolution: 0.01
      bounds_low: [0.2, -0.45, -0.02]
      bounds_high: [0.9, 0.45, 0.5]
      max_range: 1.5
      inflation: 0.01
      carve_depth: 0.2
      update_period: 10
  - name: unsafe_check
    type: unsafe_check
    after: [policy]
    params: {gripper_points: [0.0, 0.04, 0.08], gripper_radii: [0.015, 0.03, 0.04], horizon: 3,
             max_clearance: 0.2}
