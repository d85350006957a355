add_library(flexnav_core STATIC
  chain_simulator.cpp
  cradle_bending.cpp
  curvature_curve.cpp
  follow_the_leader.cpp
  imu_kinematics.cpp
  instrument.cpp
  mems_error_model.cpp
  motion_profile.cpp
  path_smoothing.cpp
  polyline.cpp
  scenarios.cpp)
target_include_directories(flexnav_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(flexnav_core PUBLIC Eigen3::Eigen)
