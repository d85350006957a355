find_package(Threads REQUIRED)
add_library(flexnav_io STATIC
  files/atomic_file.cpp
  files/output_lock.cpp
  files/binary_stl.cpp
  files/bounded_json.cpp
  files/calibration_json.cpp
  files/csv_rows.cpp
  files/csv_table.cpp
  files/eigen_json.cpp
  files/fiducials.cpp
  files/imu_csv.cpp
  files/input_paths.cpp
  files/instrument_json.cpp
  files/orientation_csv.cpp
  files/path_json.cpp
  files/plus_sequence.cpp
  files/shape_plus_sequence.cpp
  files/pose_csv.cpp
  files/raw_scale_json.cpp
  files/sample_limits.cpp
  files/shape_csv.cpp
  files/slicer_markups.cpp
  files/text_format.cpp
  files/transform_json.cpp
  files/triangle_mesh.cpp
  process/stop_request.cpp
  protocol/frame_continuity.cpp
  protocol/frame_decoder.cpp
  protocol/text_line_decoder.cpp
  protocol/wire_decoder.cpp
  transport/byte_source.cpp
  transport/device_registry.cpp
  transport/line_source.cpp
  transport/pseudo_terminal.cpp
  recording/live_recording.cpp
  recording/recording.cpp
  recording/recording_samples.cpp
  recording/replay_source.cpp
  recording/timed_frames.cpp
  live/base_feed.cpp
  live/base_feed_report.cpp
  live/chain_shape_setup.cpp
  live/device_clock.cpp
  live/device_stream.cpp
  live/frame_shape_tracker.cpp
  live/live_base_track.cpp
  live/recording_shapes.cpp
  live/replayed_base.cpp
  live/stream_health.cpp
  live/stream_processor.cpp
  live/stream_recorder.cpp
  live/tracker_pose_gate.cpp
  devices/digitizer.cpp
  igtl/igtl_drops_json.cpp
  igtl/igtl_header.cpp
  igtl/igtl_message_reader.cpp
  igtl/igtl_messages.cpp
  igtl/igtl_peer.cpp
  igtl/igtl_pose_receiver.cpp
  igtl/igtl_server.cpp
  igtl/igtl_shape_state.cpp
  ${PROJECT_SOURCE_DIR}/resources/firmware/flexnav_frame.c
  ${PROJECT_SOURCE_DIR}/resources/firmware/flexnav_text_line.c)
target_include_directories(flexnav_io PUBLIC "${PROJECT_SOURCE_DIR}/resources/firmware")
target_link_libraries(flexnav_io PUBLIC flexnav_core nlohmann_json::nlohmann_json PRIVATE assimp::assimp FlexNav::OpenIGTLink Threads::Threads)

# The simulation's own writers and the virtual microcontroller: the only io that links the simulator.
add_library(flexnav_io_sim STATIC
  devices/simulated_stream.cpp
  devices/virtual_device.cpp
  files/loop_truth_json.cpp
  files/simulation_files.cpp)
target_link_libraries(flexnav_io_sim PUBLIC flexnav_io flexnav_sim)

add_subdirectory(vision)
