#pragma once
// The magnetometer turned into its accelerometer's axes. An ellipsoid fit cannot see a rotation
// of a triad's axes (core/ellipsoid_model.h) and the cradle reference takes out one rotation per
// IMU, so the rotation between an IMU's magnetometer and accelerometer (cross-axis terms of a
// few per cent: about a degree) is left, and turns into a heading error that changes with the
// sensor's orientation. In a uniform field the angle between gravity and the field (the dip) is
// the same in every pose; the rotation R that makes it so, with that dip, is fitted by Ceres to
// the still samples (f specific force, m field, both calibrated and of unit length):
//   r_k = f_k . (R m_k) + sin(dip)
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct MagAlignment {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // field in the magnetometer's axes -> the accelerometer's
  double rotation_deg = 0.0;
  double dip_deg = 0.0;       // + = field below the horizon
  double dip_rms_deg = 0.0;   // of the samples about it, after the rotation
  bool fitted = false;        // false: too few still samples, no convergence or a rotation over
                              // 5 deg (a field that changed, not the sensor): the identity is returned
};

/// `accel` and `mag` pairs taken at the same still instants.
MagAlignment alignMagnetometer(const std::vector<Eigen::Vector3d>& accel, const std::vector<Eigen::Vector3d>& mag);

}  // namespace flexnav
