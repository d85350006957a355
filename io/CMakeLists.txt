add_library(flexnav_io STATIC
  atomic_file.cpp
  csv_table.cpp
  instrument_json.cpp
  path_json.cpp
  simulation_files.cpp
  triangle_mesh.cpp)
target_link_libraries(flexnav_io PUBLIC flexnav_core PRIVATE nlohmann_json::nlohmann_json assimp::assimp)
