# Systems, one folder per concern, one system per file pair.

# Tasks: every folder under tasks/ with a task.cc is a task (systems/tasks/task.h); its sources
# join the library and all_tasks.cc lists its make_<folder>_task().
file(GLOB OHPRL_TASK_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tasks/*)
set(OHPRL_TASK_SOURCES)
set(OHPRL_TASK_DECLARATIONS "")
set(OHPRL_TASK_CALLS "")
foreach(dir ${OHPRL_TASK_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/task.cc)
    get_filename_component(task ${dir} NAME)
    file(GLOB task_sources CONFIGURE_DEPENDS ${dir}/*.cc)
    list(APPEND OHPRL_TASK_SOURCES ${task_sources})
    string(APPEND OHPRL_TASK_DECLARATIONS "std::unique_ptr<const Task> make_${task}_task();\n")
    string(APPEND OHPRL_TASK_CALLS "    out.push_back(make_${task}_task());\n")
  endif()
endforeach()
configure_file(tasks/all_tasks.cc.in ${CMAKE_CURRENT_BINARY_DIR}/all_tasks.cc @ONLY)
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
  human/novice_reference.cc
  human/spacemouse_operator.cc
  human/keyboard.cc
  human/keyboard_operator.cc
  human/gamepad.cc
  human/gamepad_operator.cc
  human/evdev_gamepad.cc
  human/spacenav_source.cc
  learn/actor_step.cc
  learn/actor_terms.cc
  learn/base_rl_update.cc
  learn/bc_actor_update.cc
  learn/cost_actor_update.cc
  learn/cost_critic_update.cc
  learn/imitation_update.cc
  learn/lagrangian_actor_update.cc
  learn/multiplier_update.cc
  learn/silri_terms.cc
  learn/target_actor_update.cc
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
  reward/image_features_source.cc
  reward/combined_features.cc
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
  tasks/task.cc
  tasks/task_common.cc
  ${OHPRL_TASK_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/all_tasks.cc)
# a real SpaceMouse through spacenavd (systems/human/spacenav_source.cc)
find_library(SPNAV_LIBRARY spnav REQUIRED)
target_link_libraries(ohprl_systems PUBLIC ohprl_pipeline ohprl_components ohprl_nn
                                            mujoco::mujoco Eigen3::Eigen PRIVATE ${SPNAV_LIBRARY})
# offscreen rendering (the camera systems, videos): the only GL library in a binary must be
# OSMesa (see scene_renderer.h); ohprl_render names it for the code that renders
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
target_sources(ohprl_systems PRIVATE sim/scene_renderer.cc sensors/rgb_camera.cc)
target_link_libraries(ohprl_systems PRIVATE ${OSMESA_LIBRARY} opencv_imgproc opencv_core)
# the frozen image encoders: ohprl's own, and ONNX networks through OpenCV's dnn module
target_sources(ohprl_systems PRIVATE vision/encoder_frame_recorder.cc vision/encoder_training.cc
                                     vision/frozen_encoder.cc
                                     vision/image_encoder.cc)
target_link_libraries(ohprl_systems PRIVATE opencv_dnn)
add_library(ohprl_render INTERFACE)
target_link_libraries(ohprl_render INTERFACE ohprl_systems)

# where `method:` finds pipelines/methods unless $OHPRL_PIPELINES says otherwise
set_source_files_properties(register_builtin.cc PROPERTIES
  COMPILE_DEFINITIONS OHPRL_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")

# where scenes are found unless $OHPRL_ASSETS says otherwise
set_source_files_properties(sim/mujoco_scene.cc PROPERTIES
  COMPILE_DEFINITIONS OHPRL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
