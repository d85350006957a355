# The estimators (no simulation code: core/sim is its own library, linked by what simulates).
add_library(flexnav_core STATIC
  common/instrument.cpp
  common/key_frames.cpp
  common/memory_bound.cpp
  common/pose_check.cpp
  common/pose_track.cpp
  geometry/curvature_curve.cpp
  geometry/extreme_points.cpp
  geometry/path_smoothing.cpp
  geometry/plan_progress.cpp
  geometry/polyline.cpp
  calibration/chain_calibration.cpp
  calibration/ellipsoid_model.cpp
  calibration/gyro_alignment.cpp
  calibration/gyro_bias.cpp
  calibration/mag_alignment.cpp
  calibration/sensor_calibration.cpp
  calibration/still_detector.cpp
  calibration/triad_calibration.cpp
  orientation/ahrs.cpp
  orientation/field_rotation_check.cpp
  orientation/chain_orientation.cpp
  orientation/gyro_bias_filter.cpp
  orientation/orientation_error.cpp
  orientation/orientation_paper.cpp
  orientation/trajectory.cpp
  shape/cradle_reference.cpp
  shape/cradle_start.cpp
  shape/look_ahead_tracker.cpp
  shape/centreline_poses.cpp
  shape/loop_detection.cpp
  shape/shape_loops.cpp
  shape/shape_series.cpp
  shape/forming_loop.cpp
  shape/forming_loop_events.cpp
  shape/lumen_atlas.cpp
  shape/path_memory.cpp
  shape/path_slip.cpp
  shape/shape_curve.cpp
  shape/shape_error.cpp
  shape/shape_paper.cpp
  shape/shape_pipeline.cpp
  shape/shape_quality.cpp
  shape/shape_trust_report.cpp
  shape/shape_reconstructor.cpp
  shape/shape_tracker.cpp
  shape/tangent_smoother.cpp
  shape/tip_on_plan.cpp
  shape/transformed_shapes.cpp
  registration/transform_graph.cpp
  registration/registration.cpp
  registration/registration_accuracy.cpp)
target_include_directories(flexnav_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(flexnav_core PUBLIC Eigen3::Eigen Ceres::ceres)

add_subdirectory(sim)
