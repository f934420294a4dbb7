# Plain data: one header per component family (and the names of their enums).
add_library(ohprl_components baselines.cc episode.cc learner.cc operator.cc safety.cc)
target_link_libraries(ohprl_components PUBLIC ohprl_core ohprl_geometry ohprl_learn)
