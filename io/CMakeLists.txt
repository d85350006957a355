add_library(flexnav_io STATIC
  atomic_file.cpp
  calibration_json.cpp
  csv_table.cpp
  digitizer.cpp
  eigen_json.cpp
  fiducials.cpp
  imu_csv.cpp
  instrument_json.cpp
  line_source.cpp
  orientation_csv.cpp
  path_json.cpp
  text_format.cpp
  transform_json.cpp
  simulation_files.cpp
  triangle_mesh.cpp)
target_link_libraries(flexnav_io PUBLIC flexnav_core nlohmann_json::nlohmann_json PRIVATE assimp::assimp)

add_subdirectory(vision)
