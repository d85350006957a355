#include "core/sim/calibration_truth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/units.h"

namespace flexnav {

namespace {

// Directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<Eigen::Vector3d> sphereDirections(int count = 400) {
  std::vector<Eigen::Vector3d> directions;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / count, r = std::sqrt(1.0 - z * z);
    directions.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return directions;
}

// The magnitudes `calibration` gives to the readings (M v + bias) of every true v of `magnitude`.
std::vector<double> calibratedMagnitudes(const EllipsoidCalibration& calibration, const Eigen::Matrix3d& m,
                                         const Eigen::Vector3d& bias, double magnitude) {
  std::vector<double> norms;
  for (const Eigen::Vector3d& d : sphereDirections()) norms.push_back(calibration.apply(m * (magnitude * d) + bias).norm());
  return norms;
}

double worstRelativeDeviation(const std::vector<double>& norms, double reference) {
  double worst = 0.0;
  for (double n : norms) worst = std::max(worst, std::abs(n - reference) / reference);
  return worst;
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

template <typename Value>
ErrorSpread spreadOf(const std::vector<SensorCalibrationError>& errors, Value value) {
  ErrorSpread s;
  for (const SensorCalibrationError& e : errors) {
    s.max = std::max(s.max, value(e));
    s.rms += value(e) * value(e);
  }
  if (!errors.empty()) s.rms = std::sqrt(s.rms / errors.size());
  return s;
}

}  // namespace

SensorCalibrationError calibrationErrorAgainstTruth(const SensorCalibrationReport& fitted, const SensorErrorTruth& truth,
                                                    double gravity_mps2, double field_uT) {
  const EllipsoidCalibration none;  // identity: the raw reading
  SensorCalibrationError e;
  e.sensor = fitted.sensor;
  e.accel_norm_rel = worstRelativeDeviation(
      calibratedMagnitudes(fitted.accel.calibration, truth.accel_matrix, truth.accel_bias_mps2, gravity_mps2), gravity_mps2);
  e.raw_accel_norm_rel =
      worstRelativeDeviation(calibratedMagnitudes(none, truth.accel_matrix, truth.accel_bias_mps2, gravity_mps2), gravity_mps2);
  // The magnetometer is fitted normalised (the field's magnitude is not known): its scale is its own.
  const std::vector<double> mag = calibratedMagnitudes(fitted.mag.calibration, truth.mag_matrix, truth.mag_bias_uT, field_uT);
  e.mag_norm_rel = worstRelativeDeviation(mag, mean(mag));
  e.raw_mag_norm_rel = worstRelativeDeviation(calibratedMagnitudes(none, truth.mag_matrix, truth.mag_bias_uT, field_uT), field_uT);
  e.gyro_bias_dps = (fitted.gyro.bias_radps - truth.gyro_bias_radps).norm() / kDegToRad;
  e.raw_gyro_bias_dps = truth.gyro_bias_radps.norm() / kDegToRad;
  return e;
}

std::vector<SensorCalibrationError> calibrationErrorsAgainstTruth(const std::vector<SensorCalibrationReport>& fitted,
                                                                  const std::vector<SensorErrorTruth>& truth,
                                                                  double gravity_mps2, double field_uT) {
  std::vector<SensorCalibrationError> errors;
  for (const SensorCalibrationReport& r : fitted) {
    const auto t = std::find_if(truth.begin(), truth.end(), [&](const SensorErrorTruth& s) { return s.sensor == r.sensor; });
    if (t == truth.end()) throw std::invalid_argument("sensor " + std::to_string(r.sensor) + " has no truth to compare with");
    errors.push_back(calibrationErrorAgainstTruth(r, *t, gravity_mps2, field_uT));
  }
  return errors;
}

ChainCalibrationErrors spreadOverSensors(const std::vector<SensorCalibrationError>& errors) {
  using E = const SensorCalibrationError&;
  return {spreadOf(errors, [](E e) { return 100.0 * e.accel_norm_rel; }),
          spreadOf(errors, [](E e) { return 100.0 * e.raw_accel_norm_rel; }),
          spreadOf(errors, [](E e) { return 100.0 * e.mag_norm_rel; }),
          spreadOf(errors, [](E e) { return 100.0 * e.raw_mag_norm_rel; }),
          spreadOf(errors, [](E e) { return e.gyro_bias_dps; }),
          spreadOf(errors, [](E e) { return e.raw_gyro_bias_dps; })};
}

}  // namespace flexnav
