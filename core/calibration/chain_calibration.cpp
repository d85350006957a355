#include "core/calibration/chain_calibration.h"

#include <stdexcept>
#include <string>

#include "core/calibration/still_detector.h"

namespace flexnav {

std::vector<SensorCalibrationReport> calibrateChainReports(const std::map<int, std::vector<ImuSample>>& samples,
                                                          double gravity_mps2, int still_window) {
  std::vector<SensorCalibrationReport> reports;
  for (const auto& [id, list] : samples) {
    reports.push_back(calibrateSensor(list, gravity_mps2, still_window));
    reports.back().sensor = id;
  }
  return reports;
}

std::map<int, SensorCalibration> calibrateChain(const std::map<int, std::vector<ImuSample>>& samples,
                                                double gravity_mps2, int still_window) {
  std::map<int, SensorCalibration> chain;
  for (const SensorCalibrationReport& r : calibrateChainReports(samples, gravity_mps2, still_window))
    chain[r.sensor] = {r.accel.calibration, r.mag.calibration, r.gyro.bias_radps, r.gyro_alignment.matrix};
  return chain;
}

StillFieldPairs stillFieldPairs(const std::vector<Eigen::Vector3d>& raw_accel, const EllipsoidCalibration& accel,
                                const std::vector<Eigen::Vector3d>& raw_mag, const EllipsoidCalibration& mag,
                                int still_window) {
  if (raw_accel.size() != raw_mag.size()) throw std::invalid_argument("accelerometer and magnetometer sample counts differ");
  const std::vector<bool> still = detectStill(raw_accel, {still_window, 4.0});
  StillFieldPairs pairs;
  for (size_t i = 0; i < raw_accel.size(); ++i)
    if (still[i]) {
      pairs.accel.push_back(accel.apply(raw_accel[i]));
      pairs.mag.push_back(mag.apply(raw_mag[i]));
    }
  return pairs;
}

namespace {

GyroAlignment alignGyroscopeToRecording(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& raw_gyro,
                                        const std::vector<Eigen::Vector3d>& raw_accel, const std::vector<Eigen::Vector3d>& raw_mag,
                                        const SensorCalibrationReport& r, int still_window) {
  std::vector<Eigen::Vector3d> rates, accel, mag;
  for (size_t i = 0; i < raw_gyro.size(); ++i) {
    rates.push_back(raw_gyro[i] - r.gyro.bias_radps);
    accel.push_back(r.accel.calibration.apply(raw_accel[i]));
    mag.push_back(r.mag.calibration.apply(raw_mag[i]));
  }
  return alignGyroscope(t_s, rates, accel, mag, detectStill(raw_accel, {still_window, 4.0}));
}

}  // namespace

SensorCalibrationReport calibrateSensor(const std::vector<ImuSample>& samples, double gravity_mps2,
                                        int still_window) {
  SensorCalibrationReport r;
  r.sensor = samples.empty() ? 0 : samples.front().sensor;
  std::vector<Eigen::Vector3d> accel, gyro, mag;
  std::vector<double> t_s;
  for (const auto& s : samples) {
    t_s.push_back(s.t_s);
    accel.push_back(s.accel_mps2);
    gyro.push_back(s.gyro_radps);
    mag.push_back(s.mag_uT);
  }
  TriadCalibrationSettings accel_settings;
  accel_settings.model = EllipsoidModel::kFull;
  accel_settings.kind = SensorKind::kAccelerometer;
  accel_settings.reference_norm = gravity_mps2;  // the local g is known
  accel_settings.static_only = true;             // motion adds its acceleration to g
  accel_settings.still_window = still_window;
  TriadCalibrationSettings mag_settings = accel_settings;
  mag_settings.kind = SensorKind::kMagnetometer;
  mag_settings.reference_norm = 0.0;  // the field's magnitude is fitted
  mag_settings.static_only = false;   // motion does not change the field
  const std::string where = "sensor " + std::to_string(r.sensor) + ": ";
  try {
    r.accel = calibrateTriad(accel, accel_settings);
    r.gyro = estimateGyroBias(gyro, still_window);
    r.mag = calibrateTriad(mag, mag_settings);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + e.what());
  }
  r.field_uT = r.mag.calibration.reference_norm;
  const StillFieldPairs still = stillFieldPairs(accel, r.accel.calibration, mag, r.mag.calibration, still_window);
  const MagAlignment alignment = alignMagnetometer(still.accel, still.mag);
  r.mag.calibration.matrix = alignment.rotation * r.mag.calibration.matrix;
  r.mag_alignment_deg = alignment.rotation_deg;
  r.dip_deg = alignment.dip_deg;
  r.dip_std_deg = alignment.dip_std_deg;
  r.gyro_alignment = alignGyroscopeToRecording(t_s, gyro, accel, mag, r, still_window);
  return r;
}

}  // namespace flexnav
