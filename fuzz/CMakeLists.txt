# libFuzzer targets (clang's -fsanitize=fuzzer, with ASan and UBSan): the `fuzz` preset builds
# them, scripts/fuzz.sh seeds and runs them. One target per reader of what users hand ohprl.
add_executable(make_fuzz_seeds make_fuzz_seeds.cc)
target_link_libraries(make_fuzz_seeds PRIVATE ohprl_systems ohprl_run ohprl_bridge)

set(OHPRL_FUZZ_TARGETS)
function(ohprl_fuzz_target name)
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  set(OHPRL_FUZZ_TARGETS ${OHPRL_FUZZ_TARGETS} ${name}_fuzz PARENT_SCOPE)
endfunction()

ohprl_fuzz_target(safetensors ohprl_nn)
ohprl_fuzz_target(pipeline ohprl_systems)
ohprl_fuzz_target(demonstrations ohprl_systems)
ohprl_fuzz_target(reward_labels ohprl_systems)
ohprl_fuzz_target(reward_model ohprl_systems)
ohprl_fuzz_target(checkpoint ohprl_systems ohprl_run)
ohprl_fuzz_target(robot_protocol ohprl_bridge)
target_compile_definitions(pipeline_fuzz PRIVATE
                           OHPRL_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")

# `cmake --build --preset fuzz` builds these and what they need, not the CLI
add_custom_target(fuzz_all ALL DEPENDS make_fuzz_seeds ${OHPRL_FUZZ_TARGETS})
