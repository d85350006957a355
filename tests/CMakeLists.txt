find_package(GTest REQUIRED)
include(GoogleTest)

# core, by concept (tests/core/<concept>), on the simulator and on the project's real data.
add_executable(flexnav_core_tests
  core/calibration/test_calibration.cpp
  core/calibration/test_calibration_costs.cpp
  core/calibration/test_calibration_data.cpp
  core/calibration/test_gyro_alignment.cpp
  core/common/test_instrument.cpp
  core/common/test_key_frames.cpp
  core/common/test_memory_bound.cpp
  core/geometry/test_curvature_curve.cpp
  core/geometry/test_extreme_points.cpp
  core/geometry/test_path_fit.cpp
  core/geometry/test_plan_progress.cpp
  core/orientation/test_ahrs_filters.cpp
  core/orientation/test_broad_orientation.cpp
  core/orientation/test_orientation.cpp
  core/orientation/test_slow_rotation.cpp
  core/orientation/test_field_account.cpp
  core/orientation/test_field_rotation.cpp
  core/orientation/test_held_out_rotation.cpp
  core/orientation/test_trajectory.cpp
  core/orientation/test_leave_one_trial_out.cpp
  core/orientation/test_ahrs_selection.cpp
  core/orientation/test_orientation_smoother.cpp
  core/registration/test_registration.cpp
  core/registration/test_registration_accuracy.cpp
  core/shape/test_forming_loop_events.cpp
  core/shape/test_shape.cpp
  core/shape/test_shape_quality.cpp
  core/shape/test_shape_simulated.cpp
  core/shape/test_tip_on_plan.cpp
  core/shape/test_transformed_shapes.cpp
  core/sim/test_demo_scenario.cpp
  core/sim/test_loop_forming.cpp
  core/sim/test_mems_error_model.cpp
  core/sim/test_motion_profile.cpp
  core/sim/test_raw_chain_generator.cpp
  core/sim/test_simulator.cpp
  core/sim/test_truth_lookups.cpp)
target_link_libraries(flexnav_core_tests PRIVATE flexnav_core flexnav_sim flexnav_io_sim GTest::gtest_main)
target_include_directories(flexnav_core_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_core_tests PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(flexnav_core_tests DISCOVERY_TIMEOUT 60)

# io, by concept (tests/io/<concept>).
add_executable(flexnav_io_tests
  io/devices/test_digitizer.cpp
  io/files/test_atomic_file.cpp
  io/files/test_broad_trials.cpp
  io/files/test_bounded_json.cpp
  io/files/test_calibrated_imu_chain.cpp
  io/files/test_csv_table.cpp
  io/files/test_fiducials.cpp
  io/files/test_instrument_json.cpp
  io/files/test_output_lock.cpp
  io/files/test_plus_sequence.cpp
  io/files/test_path_and_mesh.cpp
  io/files/test_simulation_files.cpp
  io/files/test_stl_writer.cpp
  io/igtl/test_igtl_client_latency.cpp
  io/igtl/test_igtl_message_reader.cpp
  io/igtl/test_igtl_pose_receiver.cpp
  io/igtl/test_igtl_server.cpp
  io/live/test_base_feed.cpp
  io/live/test_igtl_shape_broadcast.cpp
  io/live/test_device_clock.cpp
  io/live/test_stream_processor.cpp
  io/live/test_tracker_pose_gate.cpp
  io/offline/test_recording_imu_csv.cpp
  io/offline/test_recording_inclinations.cpp
  io/protocol/test_frame_decoder.cpp
  io/protocol/test_text_line_decoder.cpp
  io/recording/test_recording.cpp
  io/recording/test_recording_samples.cpp
  io/recording/test_replay_source.cpp
  io/sim/test_procedure_through_device.cpp
  io/sim/test_simulated_registration_rig.cpp
  io/sim/test_virtual_device_thread.cpp
  io/transport/test_device_registry.cpp)
target_link_libraries(flexnav_io_tests PRIVATE flexnav_io_sim flexnav_io flexnav_core FlexNav::OpenIGTLink assimp::assimp nlohmann_json::nlohmann_json GTest::gtest_main util pthread)
target_include_directories(flexnav_io_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_io_tests PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(flexnav_io_tests DISCOVERY_TIMEOUT 60)

# The command line, as a user runs it (bad inputs included).
add_test(NAME cli_simulate COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_simulate_test.sh"
         "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}")

add_test(NAME cli_stream COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_stream_test.sh"
         "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli_stream PROPERTIES TIMEOUT 120)

add_test(NAME cli_orient COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_orient_test.sh" "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}")
add_test(NAME cli_register COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_register_test.sh" "$<TARGET_FILE:flexnav>")
add_test(NAME cli_stereo COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_stereo_test.sh" "$<TARGET_FILE:flexnav>")
set_tests_properties(cli_stereo PROPERTIES TIMEOUT 300)

if (FLEXNAV_WITH_VTK)
  # Rendering and the plugin need an X server: the demo starts its own Xvfb when there is no
  # display (the test checks that), the plugin test runs under one.
  add_test(NAME cli_demo_renders COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_demo_test.sh"
           "$<TARGET_FILE:flexnav>" "$<TARGET_FILE:video_probe>")
  add_test(NAME plugin_loads_in_pvpython COMMAND xvfb-run -a -s "-screen 0 1920x1080x24 -noreset"
           pvpython --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/plugin/test_plugin.py"
           "$<TARGET_FILE:FlexNav>" "${PROJECT_SOURCE_DIR}/resources" "$<TARGET_FILE:flexnav>" "$<TARGET_FILE:igtl_pose_sender>")
  # Videos decoded as a player does, with FFmpeg's libraries (no ffprobe on every machine): for the
  # writer's tests and, as video_probe, for the command-line tests.
  add_library(flexnav_decoded_video STATIC ui/render/decoded_video.cpp)
  target_include_directories(flexnav_decoded_video PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(flexnav_decoded_video PUBLIC ${FLEXNAV_AVFORMAT} ${FLEXNAV_AVCODEC} ${FLEXNAV_AVUTIL})
  add_executable(video_probe tools/video_probe.cpp)
  target_link_libraries(video_probe PRIVATE flexnav_decoded_video nlohmann_json::nlohmann_json)
  add_executable(flexnav_vtk_tests core/registration/test_vtk_landmark.cpp ui/render/test_picture_writer.cpp
                 ui/render/test_mp4_writer.cpp ui/render/test_instrument_tube.cpp plugin/test_print_self.cpp plugin/test_recording_reader.cpp)
  target_link_libraries(flexnav_vtk_tests PRIVATE flexnav_render flexnav_decoded_video FlexNav::VTK flexnav_io flexnav_core
                        VTK::CommonTransforms VTK::CommonCore GTest::gtest_main)
  target_compile_definitions(flexnav_vtk_tests PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  gtest_discover_tests(flexnav_vtk_tests DISCOVERY_TIMEOUT 60)
  # Tests that draw into a window, under an X server of their own.
  add_executable(flexnav_render_window_tests ui/render/test_legend_pictures.cpp)
  target_link_libraries(flexnav_render_window_tests PRIVATE flexnav_render GTest::gtest_main)
  vtk_module_autoinit(TARGETS flexnav_render_window_tests MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
  add_test(NAME render_window_tests COMMAND xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$<TARGET_FILE:flexnav_render_window_tests>")
  add_test(NAME cli_calibrate COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_calibrate_test.sh"
           "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}")
  add_test(NAME cli_render COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_render_test.sh"
           "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}/resources" "$<TARGET_FILE:video_probe>")
  # SIGTERM/SIGINT mid-run (render among them, under its own X server), one writer per recording.
  add_test(NAME cli_stop COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_stop_test.sh"
           "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}/resources")
  add_test(NAME paraview_scene_script COMMAND xvfb-run -a -s "-screen 0 1920x1080x24 -noreset"
           bash "${CMAKE_CURRENT_SOURCE_DIR}/plugin/scene_script_test.sh"
           "$<TARGET_FILE:flexnav>" "$<TARGET_FILE:FlexNav>" "${PROJECT_SOURCE_DIR}")
  add_test(NAME paraview_client_server COMMAND xvfb-run -a -s "-screen 0 1920x1080x24 -noreset"
           bash "${CMAKE_CURRENT_SOURCE_DIR}/plugin/client_server_test.sh" "$<TARGET_FILE:FlexNav>" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(paraview_client_server PROPERTIES SKIP_RETURN_CODE 77)
  # Every property documented, no unclear label; with the help built, its pages (plugin/CMakeLists.txt).
  set(plugin_help "")
  if (FLEXNAV_PLUGIN_HELP)
    set(plugin_help "${PROJECT_BINARY_DIR}/plugin/paraview/paraview_help")
  endif ()
  add_test(NAME plugin_xml_documented COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/plugin/check_plugin_xml.py"
           "${PROJECT_SOURCE_DIR}/plugin/paraview/FlexNav.xml" ${plugin_help})
  # The real GUI, under an X server of its own whose screen the test reads (skipped without it).
  add_test(NAME paraview_gui_state COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/plugin/gui_state_test.sh"
           "$<TARGET_FILE:flexnav>" "$<TARGET_FILE:FlexNav>" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(paraview_gui_state PROPERTIES SKIP_RETURN_CODE 77)
  # `xvfb-run -a` picks a free display racily: never two X servers starting at once. And every
  # server runs with -noreset: by default Xvfb resets when its last client leaves, dropping a
  # client that connects meanwhile ("bad X server connection"; a pvpython run after another).
  set_tests_properties(cli_demo_renders plugin_loads_in_pvpython cli_calibrate cli_render cli_stop paraview_scene_script
                       paraview_client_server paraview_gui_state render_window_tests PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb)
endif ()


add_executable(flexnav_vision_tests io/vision/test_stereo.cpp io/vision/test_stereo_reprojection.cpp)
target_link_libraries(flexnav_vision_tests PRIVATE flexnav_io_sim flexnav_vision GTest::gtest_main)
gtest_discover_tests(flexnav_vision_tests DISCOVERY_TIMEOUT 60)

# Every parser fuzzed for a bounded time (FLEXNAV_FUZZ_SECONDS each, default 30) in a clang build
# of its own, when clang is there (flexnav.sh installs it).
find_program(FLEXNAV_CLANGXX clang++)
if (FLEXNAV_CLANGXX AND NOT FLEXNAV_FUZZ)
  set(FLEXNAV_FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs in ctest")
  add_test(NAME fuzz_parsers COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz_targets.sh"
           "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/fuzz" "${FLEXNAV_FUZZ_SECONDS}")
  set_tests_properties(fuzz_parsers PROPERTIES TIMEOUT 1800)
endif ()

# The libFuzzer targets (cmake -DFLEXNAV_FUZZ=ON with clang): one per tests/fuzz/fuzz_NAME.cpp,
# seeded from tests/fuzz/corpus_NAME.
if (FLEXNAV_FUZZ)
  foreach (name frame_decoder text_line_decoder recording_reader csv_table json_files fiducials binary_stl plus_sequence
                igtl_pose_stream igtl_requests)
    add_executable(fuzz_${name} fuzz/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE flexnav_io)
    target_include_directories(fuzz_${name} PRIVATE "${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach ()
endif ()
add_test(NAME cli_shape COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_shape_test.sh" "$<TARGET_FILE:flexnav>")
add_test(NAME cli_interop COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_interop_test.sh" "$<TARGET_FILE:flexnav>"
         "${PROJECT_SOURCE_DIR}/resources")
# Every subcommand over a table of bad inputs, numbers and outputs (ui/cli_bad_input_sweep.py).
add_test(NAME cli_bad_input_sweep COMMAND xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_bad_input_sweep.py"
         "$<TARGET_FILE:flexnav>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli_bad_input_sweep PROPERTIES TIMEOUT 1800)
if (FLEXNAV_WITH_VTK)
  # Its demo cases would each start an X server (`xvfb-run -a`, racing the X tests' for a display
  # number: a plugin test once lost its server to one). One server for the whole sweep, under the lock.
  set_tests_properties(cli_bad_input_sweep PROPERTIES RESOURCE_LOCK xvfb)
endif ()
set_tests_properties(cli_shape PROPERTIES TIMEOUT 300)


add_subdirectory(bench)

# The firmware: its encoder alone, the example firmware on a simulated board, the Cortex-M4 build.
add_subdirectory(firmware)

# OpenIGTLink peers made with the OpenIGTLink library only, for the command-line test of serve-igtl and --base-igtl.
foreach (tool igtl_pose_sender igtl_probe)
  add_executable(${tool} tools/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE FlexNav::OpenIGTLink Eigen3::Eigen nlohmann_json::nlohmann_json pthread)
  target_include_directories(${tool} PRIVATE "${PROJECT_SOURCE_DIR}")
endforeach ()
add_test(NAME cli_igtl COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_igtl_test.sh" "$<TARGET_FILE:flexnav>"
         "$<TARGET_FILE:igtl_pose_sender>" "$<TARGET_FILE:igtl_probe>" "${PROJECT_SOURCE_DIR}/resources")
set_tests_properties(cli_igtl PROPERTIES TIMEOUT 300)

# The folder layering (docs/architecture.md): no include from a lower folder into a higher one;
# its self-test proves a bad include is caught.
add_test(NAME layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers_self_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.py --self-test ${PROJECT_SOURCE_DIR})
