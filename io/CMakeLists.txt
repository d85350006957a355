find_package(Threads REQUIRED)
add_library(flexnav_io STATIC
  atomic_file.cpp
  byte_source.cpp
  calibration_json.cpp
  chain_shape_setup.cpp
  csv_table.cpp
  device_stream.cpp
  digitizer.cpp
  eigen_json.cpp
  fiducials.cpp
  frame_continuity.cpp
  frame_decoder.cpp
  frame_shape_tracker.cpp
  ${PROJECT_SOURCE_DIR}/resources/firmware/flexnav_frame.c
  ${PROJECT_SOURCE_DIR}/resources/firmware/flexnav_text_line.c
  imu_csv.cpp
  instrument_json.cpp
  line_source.cpp
  live_recording.cpp
  orientation_csv.cpp
  path_json.cpp
  pose_csv.cpp
  shape_csv.cpp
  pseudo_terminal.cpp
  raw_scale_json.cpp
  recording.cpp
  recording_shapes.cpp
  replay_source.cpp
  stream_processor.cpp
  stream_recorder.cpp
  text_format.cpp
  text_line_decoder.cpp
  transform_json.cpp
  simulation_files.cpp
  triangle_mesh.cpp
  wire_decoder.cpp
  virtual_device.cpp)
target_include_directories(flexnav_io PUBLIC "${PROJECT_SOURCE_DIR}/resources/firmware")
target_link_libraries(flexnav_io PUBLIC flexnav_core nlohmann_json::nlohmann_json PRIVATE assimp::assimp Threads::Threads)

add_subdirectory(vision)
