# The robot protocol (docs/robot-protocol.md): its messages and their checked decoding. Needs
# nothing of the engine, so a robot-side server can link it alone.
add_library(ohprl_bridge robot_protocol.cc robot_server_core.cc)
target_include_directories(ohprl_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ohprl_bridge PRIVATE nlohmann_json::nlohmann_json)
