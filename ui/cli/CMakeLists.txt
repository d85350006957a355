# The flexnav program: one file a subcommand, each parsing its options and calling the libraries.
add_executable(flexnav
  main.cpp
  calibration_report.cpp
  cmd_calibrate.cpp
  command_index.cpp
  cmd_digitize.cpp
  cmd_frames.cpp
  cmd_import_mha.cpp
  cmd_info.cpp
  cmd_mesh_info.cpp
  cmd_orient.cpp
  orientation_choice_report.cpp
  cmd_plan.cpp
  cmd_record.cpp
  cmd_register.cpp
  cmd_replay.cpp
  cmd_serve_igtl.cpp
  cmd_shape.cpp
  cmd_simulate.cpp
  cmd_stereo.cpp
  option_rules.cpp)
target_compile_definitions(flexnav PRIVATE "FLEXNAV_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(flexnav PRIVATE flexnav_ui_common flexnav_vision flexnav_io_sim flexnav_io flexnav_sim flexnav_core
  CLI11::CLI11 nlohmann_json::nlohmann_json)
if (FLEXNAV_WITH_VTK)
  target_sources(flexnav PRIVATE cmd_demo.cpp cmd_render.cpp)
  target_compile_definitions(flexnav PRIVATE FLEXNAV_WITH_VTK)
  target_link_libraries(flexnav PRIVATE flexnav_demo flexnav_render FlexNav::VTK VTK::InteractionStyle)
  vtk_module_autoinit(TARGETS flexnav MODULES
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingContextOpenGL2)
endif ()
