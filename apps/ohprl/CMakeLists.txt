# The command-line program: thin, it parses flags, loads a pipeline and runs it.
add_library(ohprl_cli
  cli_args.cc
  cmd_beta_field.cc
  cmd_record_rewards.cc
  cmd_reward_classifier.cc
  cmd_demos.cc
  cmd_encoder.cc
  cmd_eval.cc
  cmd_experiment.cc
  cmd_keys.cc
  cmd_methods.cc
  cmd_profile.cc
  cmd_run.cc
  cmd_systems.cc
  cmd_train.cc
  cmd_validate.cc
  commands.cc)
target_link_libraries(ohprl_cli PUBLIC ohprl_sessions ohprl_bridge)
target_compile_definitions(ohprl_cli PRIVATE OHPRL_VERSION="${PROJECT_VERSION}")

add_executable(ohprl main.cc)
target_link_libraries(ohprl PRIVATE ohprl_cli)
