#pragma once
// The paper's orientation of one sensor (section 3), kept exactly as the named baseline "paper":
//   eq. 3: R_n = Rz(w_z T) Ry(w_y T) Rx(w_x T)      eq. 4: O_n = O_{n-1} R_n
// started from the orientation found in the first still period (paper: the cradle; here the
// accelerometer and magnetometer, since the paper's O_0 = I has no absolute heading). No drift
// correction of any kind.
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

/// Sensor-to-ENU orientation from gravity (specific force at rest, pointing up) and the
/// magnetic field (heading of its horizontal part is north): the TRIAD method.
Eigen::Quaterniond alignToEnu(const Eigen::Vector3d& accel_mps2, const Eigen::Vector3d& mag_uT);

/// One step of eq. 3-4 with sample period T.
Eigen::Matrix3d paperStep(const Eigen::Matrix3d& previous, const Eigen::Vector3d& gyro_radps, double period_s);

/// Exact integration of a rate held constant over the period: q_n = q_{n-1} Exp(w T).
Eigen::Quaterniond integrateRate(const Eigen::Quaterniond& previous, const Eigen::Vector3d& gyro_radps,
                                 double period_s);

/// The paper's method over a recording: one orientation per sample. `still_samples` from the
/// start are averaged for the initial alignment (eq. 2).
std::vector<Eigen::Quaterniond> paperOrientation(const std::vector<ImuSample>& samples, int still_samples);

}  // namespace flexnav
