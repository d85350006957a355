add_library(flexnav_core STATIC
  calibration_tumble.cpp
  ahrs.cpp
  chain_calibration.cpp
  chain_simulator.cpp
  cradle_bending.cpp
  curvature_curve.cpp
  ellipsoid_model.cpp
  gyro_bias.cpp
  follow_the_leader.cpp
  frame_graph.cpp
  imu_kinematics.cpp
  instrument.cpp
  mems_error_model.cpp
  motion_profile.cpp
  orientation_error.cpp
  orientation_paper.cpp
  path_smoothing.cpp
  polyline.cpp
  raw_chain_generator.cpp
  registration.cpp
  scenarios.cpp
  trajectory.cpp
  still_detector.cpp
  triad_calibration.cpp)
target_include_directories(flexnav_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(flexnav_core PUBLIC Eigen3::Eigen Ceres::ceres)
