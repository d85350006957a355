#include "core/calibration/gyro_bias.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/calibration/still_detector.h"
#include "core/common/units.h"

namespace flexnav {

GyroBiasEstimate estimateGyroBias(const std::vector<Eigen::Vector3d>& gyro, int still_window,
                                  double max_bias_radps) {
  for (size_t i = 0; i < gyro.size(); ++i)
    if (!gyro[i].allFinite())
      throw std::invalid_argument("sample " + std::to_string(i + 1) + " is not a number (NaN or infinite)");
  const std::vector<bool> still = detectStill(gyro, {still_window, 4.0});
  GyroBiasEstimate estimate;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < gyro.size(); ++i)
    if (still[i] && gyro[i].norm() <= max_bias_radps) {
      sum += gyro[i];
      sum_sq += gyro[i].cwiseProduct(gyro[i]);
      ++estimate.still_samples;
    }
  if (estimate.still_samples < 2 * still_window)
    throw std::invalid_argument("no still period found: record the gyroscope at rest for a few seconds");
  const double n = estimate.still_samples;
  estimate.bias_radps = sum / n;
  estimate.noise_radps = (sum_sq / n - estimate.bias_radps.cwiseProduct(estimate.bias_radps)).cwiseMax(0.0).cwiseSqrt();
  estimate.std_error_radps = estimate.noise_radps / std::sqrt(n);
  return estimate;
}

double biasMagnitude_degps(const GyroBiasEstimate& estimate) { return estimate.bias_radps.norm() * kRadToDeg; }

}  // namespace flexnav
