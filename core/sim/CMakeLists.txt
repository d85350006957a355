# The simulator: synthetic motion, IMU signals and calibration sessions with ground truth.
add_library(flexnav_sim STATIC
  calibration_truth.cpp
  calibration_tumble.cpp
  chain_simulator.cpp
  cradle_bending.cpp
  deforming_insertion.cpp
  earth_model.cpp
  follow_the_leader.cpp
  handle_twist.cpp
  imu_kinematics.cpp
  loop_forming_insertion.cpp
  mems_error_model.cpp
  moving_lumen.cpp
  motion_profile.cpp
  raw_chain_generator.cpp
  scenarios.cpp
  sensor_rotation.cpp
  sensor_disturbances.cpp
  ahrs_test_cases.cpp
  simulated_calibration.cpp)
target_link_libraries(flexnav_sim PUBLIC flexnav_core)
