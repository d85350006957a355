#pragma once
// The slow-rotation suite run through an orientation filter: the worst and rms error of each case
// (core/sim/sensor_rotation.h), shared by the test and the benchmark.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/units.h"
#include "core/orientation/ahrs.h"
#include "core/sim/sensor_rotation.h"

namespace flexnav::testing {

struct RotationCaseError {
  std::string name;
  double max_deg = 0.0, rms_deg = 0.0;
};

// A generic start: no sensor axis along a world axis.
inline Eigen::Quaterniond suiteStart() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, -0.5, 0.8).normalized())).normalized();
}

/// The ICM-20948's noise and what a calibration leaves of the gyro bias: 0.3 deg/s per axis.
inline SensorNoise datasheetNoiseAndBias() {
  SensorNoise noise;
  noise.datasheet_noise = true;
  noise.gyro_bias_radps = Eigen::Vector3d(0.3, -0.3, 0.3) * kDegToRad;
  return noise;
}

/// One case's errors from `from_s` on (after the filter's start-up), at 100 Hz.
inline RotationCaseError runRotationCase(const SensorRotationCase& c, const Eigen::Quaterniond& start,
                                         const SensorNoise& noise, std::uint64_t seed, const AhrsSettings& settings,
                                         double from_s) {
  const SensorRecording r = simulateSensorRotation(c, start, 100.0, noise, seed);
  Ahrs ahrs(settings);
  RotationCaseError e{c.name};
  double sum_sq = 0.0;
  int n = 0;
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const ImuSample& s = r.samples[i];
    ahrs.update(s.gyro_radps, s.accel_mps2, s.mag_uT, 0.01);
    if (s.t_s < from_s) continue;
    const double angle = Eigen::AngleAxisd(ahrs.orientation() * r.truth[i].conjugate()).angle() * kRadToDeg;
    e.max_deg = std::max(e.max_deg, angle);
    sum_sq += angle * angle;
    ++n;
  }
  e.rms_deg = std::sqrt(sum_sq / std::max(n, 1));
  return e;
}

/// The suite's errors from `from_s` on, each case with its own noise seed.
inline std::vector<RotationCaseError> runSlowRotationSuite(const SensorNoise& noise, const AhrsSettings& settings = {},
                                                           double from_s = 3.0, double still_s = 5.0) {
  std::vector<RotationCaseError> errors;
  std::uint64_t seed = 1;
  for (const SensorRotationCase& c : slowRotationSuite(still_s))
    errors.push_back(runRotationCase(c, suiteStart(), noise, seed++, settings, from_s));
  return errors;
}

inline double worstOf(const std::vector<RotationCaseError>& errors) {
  double worst = 0.0;
  for (const auto& e : errors) worst = std::max(worst, e.max_deg);
  return worst;
}

}  // namespace flexnav::testing
