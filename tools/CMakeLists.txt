# Research tools beside ohprl: not part of the program, built with it so that they keep compiling.
add_executable(vision_probe_frames vision_probe_frames.cc)
target_link_libraries(vision_probe_frames PRIVATE ohprl_sessions)
add_executable(robustness_figure robustness_figure.cc)
target_link_libraries(robustness_figure PRIVATE ohprl_sessions)
