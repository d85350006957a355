#pragma once
// The gyroscope turned and scaled into its accelerometer's axes. The AHRS integrates the
// gyroscope's rates and corrects them toward gravity and the field, which the accelerometer and
// magnetometer (aligned to it, core/calibration/mag_alignment.h) give in the accelerometer's
// axes. The gyroscope's own sensitivity (+-1.5 %) and cross-axis (+-2 %) errors, and its axes'
// rotation against the accelerometer's, make every turn come out a little wrong: a twisted
// shaft's sensors turn through tens of degrees and the AHRS drags the error behind it. A
// calibration recording holds still between turns, so the turn between two holds is known from
// the gravity and field directions at either end; the matrix G that makes the integrated rates
// (G * (rate - bias)) turn the first hold's directions into the second's is fitted by Ceres to
// every turn (Tedaldi et al., ICRA 2014, with the field as a second direction), then again to
// the turns that first fit leaves within 1 deg (a field disturbed in a hold, a clipped rate).
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct GyroAlignment {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();  // bias-free rate -> rate in the accelerometer's axes
  double rotation_deg = 0.0;     // the rotation part of the matrix
  double max_scale_error = 0.0;  // the largest |singular value - 1|
  double misfit_before_deg = 0.0;  // rms over the turns of the held directions' error, with the identity
  double misfit_after_deg = 0.0;   // the same with the matrix, over the turns it was fitted to
  int turns = 0;
  int turns_dropped = 0;  // misfit over 1 deg after a first fit to all: left out of the second
  bool fitted = false;  // false: too few (fitting) turns, no convergence, or an implausible matrix: the identity is returned
};

/// One sensor's calibration recording: sample times, bias-free gyroscope rates, calibrated
/// accelerometer and magnetometer readings (the magnetometer in the accelerometer's axes) and
/// which samples were still. Throws std::invalid_argument when the lists' lengths differ.
GyroAlignment alignGyroscope(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& rates_radps,
                             const std::vector<Eigen::Vector3d>& accel, const std::vector<Eigen::Vector3d>& mag,
                             const std::vector<bool>& still);

}  // namespace flexnav
