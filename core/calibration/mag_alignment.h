#pragma once
// The magnetometer turned into its accelerometer's axes. An ellipsoid fit cannot see a rotation
// of a triad's axes (core/calibration/ellipsoid_model.h) and the cradle reference takes out one rotation per
// IMU, so the rotation between an IMU's magnetometer and accelerometer (cross-axis terms of a
// few per cent: about a degree) is left, and turns into a heading error that changes with the
// sensor's orientation. In a uniform field the angle between gravity and the field (the dip) is
// the same in every pose; the rotation R that makes it so, with that dip, is fitted by Ceres to
// the still samples (f specific force, m field, both calibrated and of unit length):
//   r_k = f_k . (R m_k) + sin(dip)
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct MagAlignment {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // field in the magnetometer's axes -> the accelerometer's
  double rotation_deg = 0.0;
  double dip_deg = 0.0;       // mean over the samples after the rotation, + = field below the horizon
  double dip_std_deg = 0.0;
  bool fitted = false;        // false: too few still samples, no convergence or a rotation over
                              // 5 deg (a field that changed, not the sensor): the identity is returned
};

/// Dip angle of the field from paired calibrated accelerometer (at rest: points up) and
/// magnetometer samples: dip = asin(-(f . m) / (|f| |m|)). Returns {mean, std} in degrees.
std::pair<double, double> dipAngle_deg(const std::vector<Eigen::Vector3d>& accel,
                                       const std::vector<Eigen::Vector3d>& mag);

/// `accel` and `mag` pairs taken at the same still instants. The dip is reported whether or not
/// a rotation was fitted.
MagAlignment alignMagnetometer(const std::vector<Eigen::Vector3d>& accel, const std::vector<Eigen::Vector3d>& mag);

}  // namespace flexnav
