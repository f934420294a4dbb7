# Plain data: one header per component family.
add_library(ohprl_components INTERFACE)
target_link_libraries(ohprl_components INTERFACE ohprl_core)
