# Progress lines, where the embedded default lives, and the simulation's options: shared by the
# subcommands, the demo and the renderer's ParaView state.
add_library(flexnav_ui_common STATIC progress.cpp resource_paths.cpp simulation_setup.cpp)
target_include_directories(flexnav_ui_common PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_ui_common PRIVATE "FLEXNAV_RESOURCE_DIR=\"${FLEXNAV_RESOURCE_DIR}\"")
target_link_libraries(flexnav_ui_common PUBLIC flexnav_io flexnav_sim flexnav_core CLI11::CLI11)
