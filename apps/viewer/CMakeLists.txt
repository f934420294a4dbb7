# ohprl-viewer, the window of `--view`: its own process, because it needs GLFW's GL while ohprl
# links OSMesa (MuJoCo 2.2.2 takes the first GL it finds). Built where libglfw3-dev is
# installed; without it `--view` says so.
add_executable(ohprl-viewer main.cc viewer_window.cc)
target_link_libraries(ohprl-viewer PRIVATE ohprl_viewer_protocol mujoco::mujoco glfw
                                           opencv_imgcodecs opencv_imgproc)
# next to ohprl, which starts it from its own directory
set_target_properties(ohprl-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                              ${CMAKE_BINARY_DIR}/apps/ohprl)
