# The robot protocol (docs/robot-protocol.md): its messages and their checked decoding. Needs
# nothing of the engine, so a robot-side server can link it alone.
add_library(ohprl_bridge robot_protocol.cc robot_server_core.cc robot_link.cc curve_keys.cc
                         robot_session.cc)
target_include_directories(ohprl_bridge PUBLIC ${PROJECT_SOURCE_DIR})
# libzmq has no CMake package on Debian (cppzmq's config looks for one): pkg-config's
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq>=4.3)
target_link_libraries(ohprl_bridge PRIVATE nlohmann_json::nlohmann_json PkgConfig::ZMQ)
