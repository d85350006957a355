#pragma once
// Gyroscope bias from the still periods of a recording (paper section 2): the mean rate while
// at rest, with its standard error.
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct GyroBiasEstimate {
  Eigen::Vector3d bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d std_error_radps = Eigen::Vector3d::Zero();  // 1 sigma, white-noise assumption
  Eigen::Vector3d noise_radps = Eigen::Vector3d::Zero();      // per-sample std while still
  int still_samples = 0;
};

/// Still means a quiet window (still_detector.h) whose rate is also within `max_bias_radps`
/// (default 0.2 rad/s, twice the ICM-20948's +-5 dps tolerance): a steady turn is quiet too.
/// Throws std::invalid_argument when there is no still period long enough (>= 2 windows) or
/// a sample is not finite.
GyroBiasEstimate estimateGyroBias(const std::vector<Eigen::Vector3d>& gyro_radps, int still_window = 25,
                                  double max_bias_radps = 0.2);

/// The bias's magnitude in degrees per second, as a person reads a gyroscope's drift.
double biasMagnitude_degps(const GyroBiasEstimate& estimate);

}  // namespace flexnav
