#pragma once
// Trajectory of one sensor by double integration (paper section 3):
//   eq. 2  a0 = mean of the still start (gravity reference)
//   eq. 5  g_n = O_n^T a0      eq. 6  d_n = a_n - g_n      eq. 7  f_n = O_n d_n
//   eq. 8  v_n = v_{n-1} + f_n T                            eq. 9  r_n = r_{n-1} + v_n T
// with O_n the orientation relative to the start. "paper" uses eq. 3-4 for O_n; "zupt" uses the
// AHRS and sets the velocity to zero whenever the sensor rests (zero-velocity update). Both
// still drift between rests: 1 mg of accelerometer bias is 0.49 m after 10 s.
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

// kPaper: O_n by eq. 3-4; kExactGyro: O_n by exact quaternion integration of the gyro (no
// Euler-angle product error); kZeroVelocityUpdates: O_n from the AHRS, velocity zeroed at rest.
enum class TrajectoryMethod { kPaper, kExactGyro, kZeroVelocityUpdates };

struct TrajectoryPoint {
  double t_s;
  Eigen::Vector3d position_mm;  // in the sensor's frame at the start, from r0
  bool at_rest;
};

/// `still_samples` at the start give a0; `start_mm` is r0. Throws std::invalid_argument for
/// fewer than 2 samples.
std::vector<TrajectoryPoint> integrateTrajectory(const std::vector<ImuSample>& samples, TrajectoryMethod method,
                                                 int still_samples, const Eigen::Vector3d& start_mm = Eigen::Vector3d::Zero());

/// How far the last position lies from the first (mm): the drift, for a sensor back where it began.
double endDistance_mm(const std::vector<TrajectoryPoint>& points);

}  // namespace flexnav
