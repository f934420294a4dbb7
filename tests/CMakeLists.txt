include(GoogleTest)

# One test executable per module, as in the source tree.
# a test's limit; the sanitizers slow the end-to-end tests (whole trainings) three to five times
if(OHPRL_SANITIZE OR OHPRL_TSAN)
  set(OHPRL_TEST_TIMEOUT 900)
else()
  set(OHPRL_TEST_TIMEOUT 300)
endif()

# Each test carries a label: `unit` (a module alone, or a few systems: `ctest --preset unit`, the
# developer's loop) or, for the apps_* executables, `end_to_end` (the ohprl program run as a
# user runs it: trainings, experiments, crashes, the viewer).
function(ohprl_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OHPRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name MATCHES "^apps_")
    set(label end_to_end)
  else()
    set(label unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${OHPRL_TEST_TIMEOUT} LABELS ${label})
endfunction()

if(OHPRL_TSAN)
  # The threaded code under ThreadSanitizer: both executors on random pipelines, the async
  # training run (learner thread beside the acting side), the learner's parallel blocks and
  # critic members under tbb, the demo pipeline on 1 and 2 workers; the other tests run no
  # threads of their own and stay out of this slow build.
  ohprl_test(threads_test
    SOURCES engine/schedule/thread_sanitizer_test.cc
            engine/schedule/executor_test.cc engine/schedule/profiler_test.cc
            systems/learn/training_run_test.cc systems/learn/checkpoint_test.cc
            systems/demo/demo_systems_test.cc
    LIBS ohprl_systems ohprl_testing ohprl_run)
  return()
endif()

ohprl_test(engine_core_test
  SOURCES engine/core/world_test.cc engine/core/system_context_test.cc engine/core/random_test.cc
  LIBS ohprl_schedule ohprl_testing)

ohprl_test(engine_schedule_test
  SOURCES engine/schedule/schedule_test.cc engine/schedule/executor_test.cc
          engine/schedule/profiler_test.cc engine/schedule/deferred_signals_test.cc
  LIBS ohprl_schedule ohprl_testing)

ohprl_test(engine_pipeline_test
  SOURCES engine/pipeline/loader_errors_test.cc engine/pipeline/pipeline_test.cc
          engine/pipeline/params_test.cc
  LIBS ohprl_pipeline ohprl_testing ohprl_systems)

ohprl_test(bridge_test
  SOURCES bridge/robot_protocol_test.cc bridge/robot_server_core_test.cc
          bridge/robot_link_test.cc bridge/robot_session_test.cc
  LIBS ohprl_bridge nlohmann_json::nlohmann_json Threads::Threads)

ohprl_test(engine_nn_test
  SOURCES engine/nn/layers_gradient_test.cc engine/nn/gemm_test.cc engine/nn/conv_gradient_test.cc
          engine/nn/gemm_backend_test.cc engine/nn/optimizer_test.cc engine/nn/safetensors_test.cc
          engine/nn/conv_encoder_test.cc engine/nn/grid_means_test.cc engine/nn/bf16_products_test.cc
  LIBS ohprl_nn)

ohprl_test(systems_learn_test
  SOURCES systems/learn/losses_gradient_test.cc systems/learn/learning_sanity_test.cc
          systems/learn/checkpoint_test.cc systems/learn/demonstration_recorder_test.cc
          systems/learn/learned_policy_test.cc systems/learn/replay_sample_test.cc
          systems/learn/training_run_test.cc systems/learn/learner_systems_test.cc
          systems/learn/baseline_losses_gradient_test.cc systems/learn/baseline_systems_test.cc
  LIBS ohprl_systems ohprl_run)

# its own executable: it replaces the process's allocator entry points to count allocations
ohprl_test(learner_allocations_test
  SOURCES systems/learn/learner_allocations_test.cc support/allocation_counter.cc
  LIBS ohprl_systems ohprl_run)

ohprl_test(engine_math_test
  SOURCES engine/math/rotation_test.cc
  LIBS ohprl_core)

ohprl_test(systems_control_test
  SOURCES systems/control/impedance_test.cc
  LIBS ohprl_systems ohprl_testing)

ohprl_test(systems_tasks_test
  SOURCES systems/tasks/press_bell_test.cc systems/tasks/push_ball_test.cc
          systems/tasks/move_sandbag_test.cc systems/tasks/adversarial_policy_test.cc
  LIBS ohprl_systems ohprl_run)

ohprl_test(systems_vision_test
  SOURCES systems/vision/image_encoder_test.cc systems/vision/encoder_training_test.cc
          systems/vision/encoder_frame_recorder_test.cc
  LIBS ohprl_systems ohprl_testing ohprl_run)

ohprl_test(systems_sim_test
  SOURCES systems/sim/mujoco_physics_test.cc systems/sensors/arm_sensors_test.cc
          systems/sensors/observation_test.cc systems/sensors/rgb_camera_test.cc
          systems/arbiter/intervention_arbiter_test.cc systems/arbiter/adversarial_commands_test.cc
          systems/buffers/transition_recorder_test.cc
  LIBS ohprl_systems ohprl_testing opencv_imgproc opencv_core)

ohprl_test(engine_plot_test
  SOURCES engine/plot/line_plot_test.cc engine/plot/field_plot_test.cc
  LIBS ohprl_plot ${OpenCV_LIBS})

ohprl_test(systems_demo_test
  SOURCES systems/demo/demo_systems_test.cc systems/metrics/episode_log_test.cc
  LIBS ohprl_systems ohprl_testing ohprl_run)

ohprl_test(apps_cli_test
  SOURCES apps/cli_test.cc
  LIBS ohprl_core ohprl_nn opencv_videoio opencv_imgcodecs opencv_core)
target_compile_definitions(apps_cli_test PRIVATE OHPRL_BINARY="$<TARGET_FILE:ohprl>")
add_dependencies(apps_cli_test ohprl)

ohprl_test(apps_experiment_test
  SOURCES apps/experiment_test.cc
  LIBS ohprl_sessions)
target_compile_definitions(apps_experiment_test PRIVATE OHPRL_BINARY="$<TARGET_FILE:ohprl>")
add_dependencies(apps_experiment_test ohprl)

# submits to a real Slurm when one answers (scripts/slurm_local.sh; scripts/test.sh starts it)
ohprl_test(apps_experiment_slurm_test
  SOURCES apps/experiment_slurm_test.cc
  LIBS ohprl_sessions)
target_compile_definitions(apps_experiment_slurm_test PRIVATE OHPRL_BINARY="$<TARGET_FILE:ohprl>")
add_dependencies(apps_experiment_slurm_test ohprl)

ohprl_test(apps_crash_test
  SOURCES apps/crash_test.cc
  LIBS ohprl_core ohprl_nn)
target_compile_definitions(apps_crash_test PRIVATE OHPRL_BINARY="$<TARGET_FILE:ohprl>")
add_dependencies(apps_crash_test ohprl)

ohprl_test(systems_safety_test
  SOURCES systems/safety/ray_scene_test.cc systems/safety/unsafe_region_test.cc
          systems/safety/safety_systems_test.cc
          systems/human/simulated_operator_test.cc systems/human/operator_imperfections_test.cc
          systems/human/novice_reference_test.cc
          systems/human/spacemouse_operator_test.cc
          systems/human/keyboard_operator_test.cc systems/human/gamepad_operator_test.cc
  LIBS ohprl_systems ohprl_testing ohprl_run)

ohprl_test(systems_reward_test
  SOURCES systems/reward/reward_classifier_test.cc systems/reward/reward_model_test.cc
          systems/reward/classifier_training_test.cc systems/reward/reward_features_test.cc
  LIBS ohprl_systems ohprl_testing ohprl_run)

ohprl_test(apps_viewer_test
  SOURCES apps/viewer_test.cc
  LIBS ohprl_render mujoco::mujoco opencv_imgcodecs opencv_imgproc opencv_core)
target_compile_definitions(apps_viewer_test PRIVATE OHPRL_BINARY="$<TARGET_FILE:ohprl>")
add_dependencies(apps_viewer_test ohprl)
if(TARGET ohprl-viewer)
  add_dependencies(apps_viewer_test ohprl-viewer)
endif()

ohprl_test(sessions_metrics_file_test
  SOURCES sessions/metrics_file_test.cc
  LIBS ohprl_sessions)

ohprl_test(sessions_viewer_protocol_test
  SOURCES sessions/viewer_protocol_test.cc
  LIBS ohprl_viewer_protocol ohprl_core)
