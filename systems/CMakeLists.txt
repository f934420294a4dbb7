# Systems, one folder per concern, one system per file pair.
add_library(ohprl_systems
  arbiter/intervention_arbiter.cc
  buffers/transition_recorder.cc
  control/cartesian_impedance.cc
  control/opspace.cc
  demo/pd_policy.cc
  demo/point_mass_dynamics.cc
  demo/reach_judge.cc
  demo/reach_observe.cc
  demo/reach_reset.cc
  human/simulated_operator.cc
  human/spacemouse_operator.cc
  human/spacenav_source.cc
  learn/actor_step.cc
  learn/actor_terms.cc
  learn/base_rl_update.cc
  learn/checkpoint.cc
  learn/demonstration_recorder.cc
  learn/demonstrations.cc
  learn/gate_guided_actor_update.cc
  learn/learned_policy.cc
  learn/learner_log.cc
  learn/learner_setup.cc
  learn/online_gate_update.cc
  learn/policy_publish.cc
  learn/preference_gate_update.cc
  learn/replay_buffers.cc
  learn/replay_sample.cc
  metrics/episode_log.cc
  register_builtin.cc
  reward/classifier_training.cc
  reward/feature_provider.cc
  reward/reward_classifier.cc
  reward/reward_features.cc
  reward/reward_label_recorder.cc
  reward/reward_labels.cc
  reward/reward_model.cc
  reward/sensor_features.cc
  safety/depth_camera.cc
  safety/mujoco_ray_scene.cc
  safety/ray_scene_update.cc
  safety/unsafe_check.cc
  safety/workspace_map.cc
  sensors/arm_sensors.cc
  sensors/body_state_sensor.cc
  sensors/observation_builder.cc
  sensors/observation_features.cc
  sim/mujoco_physics.cc
  sim/mujoco_scene.cc
  tasks/press_bell_expert.cc
  tasks/press_bell_judge.cc
  tasks/press_bell_reset.cc
  tasks/press_bell_scene.cc
  tasks/move_sandbag_expert.cc
  tasks/move_sandbag_judge.cc
  tasks/move_sandbag_reset.cc
  tasks/move_sandbag_scene.cc
  tasks/push_ball_expert.cc
  tasks/push_ball_judge.cc
  tasks/push_ball_reset.cc
  tasks/push_ball_scene.cc
  tasks/task_common.cc)
# a real SpaceMouse through spacenavd (systems/human/spacenav_source.cc)
find_library(SPNAV_LIBRARY spnav REQUIRED)
target_link_libraries(ohprl_systems PUBLIC ohprl_pipeline ohprl_components ohprl_nn
                                            mujoco::mujoco Eigen3::Eigen PRIVATE ${SPNAV_LIBRARY})
# offscreen rendering: the only GL library in a binary must be OSMesa (see scene_renderer.h)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(ohprl_render sim/scene_renderer.cc)
target_link_libraries(ohprl_render PUBLIC ohprl_systems PRIVATE ${OSMESA_LIBRARY})

# where scenes are found unless $OHPRL_ASSETS says otherwise
set_source_files_properties(sim/mujoco_scene.cc PROPERTIES
  COMPILE_DEFINITIONS OHPRL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
