set(flexnav_sources
  main.cpp
  calibration_report.cpp
  cmd_calibrate.cpp
  cmd_digitize.cpp
  cmd_frames.cpp
  cmd_import_mha.cpp
  cmd_info.cpp
  cmd_mesh_info.cpp
  cmd_orient.cpp
  cmd_plan.cpp
  cmd_record.cpp
  cmd_register.cpp
  cmd_serve_igtl.cpp
  cmd_shape.cpp
  cmd_replay.cpp
  cmd_stereo.cpp
  cmd_simulate.cpp
  option_rules.cpp
  progress.cpp
  resource_paths.cpp
  simulation_setup.cpp)
if (FLEXNAV_WITH_VTK)
  find_package(X11 REQUIRED)
  list(APPEND flexnav_sources calibration_plot.cpp cmd_demo.cpp cmd_render.cpp demo_calibration_step.cpp demo_device_run.cpp
       demo_registration_step.cpp demo_report.cpp display_check.cpp paraview_state.cpp scene_frame.cpp signals_plot.cpp
       stl_writer.cpp)
  # The off-screen scene and its frame writer: the program's, the render benchmark's and tests'.
  find_library(FLEXNAV_AVUTIL avutil REQUIRED)  # to quiet FFmpeg's per-frame log lines
  add_library(flexnav_render STATIC frame_writer.cpp scene_renderer.cpp window_capture.cpp)
  target_include_directories(flexnav_render PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(flexnav_render PUBLIC flexnav_io flexnav_core FlexNav::VTK ${FLEXNAV_AVUTIL}
    VTK::FiltersSources VTK::IOImage VTK::IOMovie VTK::IOFFMPEG VTK::IOOggTheora VTK::RenderingAnnotation
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
endif ()

add_executable(flexnav ${flexnav_sources})
target_compile_definitions(flexnav PRIVATE "FLEXNAV_RESOURCE_DIR=\"${FLEXNAV_RESOURCE_DIR}\"" "FLEXNAV_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(flexnav PRIVATE flexnav_vision flexnav_io_sim flexnav_io flexnav_sim flexnav_core CLI11::CLI11 nlohmann_json::nlohmann_json)
if (FLEXNAV_WITH_VTK)
  target_compile_definitions(flexnav PRIVATE FLEXNAV_WITH_VTK)
  target_link_libraries(flexnav PRIVATE flexnav_render FlexNav::VTK X11::X11
    VTK::FiltersGeneral VTK::FiltersSources VTK::IOGeometry VTK::IOImage VTK::RenderingAnnotation VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::ChartsCore VTK::RenderingContext2D
    VTK::RenderingContextOpenGL2 VTK::ViewsContext2D)
  vtk_module_autoinit(TARGETS flexnav MODULES
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingContextOpenGL2)
endif ()
