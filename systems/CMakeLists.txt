# Systems, one folder per concern, one system per file pair.
add_library(ohprl_systems
  demo/pd_policy.cc
  demo/point_mass_dynamics.cc
  demo/reach_judge.cc
  demo/reach_observe.cc
  demo/reach_reset.cc
  metrics/episode_log.cc
  register_builtin.cc)
target_link_libraries(ohprl_systems PUBLIC ohprl_pipeline ohprl_components)
