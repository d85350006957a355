#include "core/chain_calibration.h"

#include <stdexcept>
#include <string>

#include "core/still_detector.h"

namespace flexnav {

std::map<int, SensorCalibration> calibrateChain(const std::map<int, std::vector<ImuSample>>& samples,
                                                double gravity_mps2, int still_window) {
  std::map<int, SensorCalibration> chain;
  for (const auto& [id, list] : samples) {
    const SensorCalibrationReport r = calibrateSensor(list, gravity_mps2, still_window);
    chain[id] = {r.accel.calibration, r.mag.calibration, r.gyro.bias_radps};
  }
  return chain;
}

SensorCalibrationReport calibrateSensor(const std::vector<ImuSample>& samples, double gravity_mps2,
                                        int still_window) {
  SensorCalibrationReport r;
  r.sensor = samples.empty() ? 0 : samples.front().sensor;
  std::vector<Eigen::Vector3d> accel, gyro, mag;
  for (const auto& s : samples) {
    accel.push_back(s.accel_mps2);
    gyro.push_back(s.gyro_radps);
    mag.push_back(s.mag_uT);
  }
  const std::string where = "sensor " + std::to_string(r.sensor) + ": ";
  try {
    r.accel = calibrateTriad(accel, {EllipsoidModel::kFull, SensorKind::kAccelerometer, gravity_mps2, 0.0, true, still_window});
    r.gyro = estimateGyroBias(gyro, still_window);
    r.mag = calibrateTriad(mag, {EllipsoidModel::kFull, SensorKind::kMagnetometer, 0.0, 0.0, false, still_window});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + e.what());
  }
  r.field_uT = r.mag.calibration.reference_norm;
  const std::vector<bool> still = detectStill(accel, {still_window, 4.0});
  std::vector<Eigen::Vector3d> still_accel, still_mag;
  for (size_t i = 0; i < samples.size(); ++i)
    if (still[i]) {
      still_accel.push_back(r.accel.calibration.apply(accel[i]));
      still_mag.push_back(r.mag.calibration.apply(mag[i]));
    }
  const MagAlignment alignment = alignMagnetometer(still_accel, still_mag);
  r.mag.calibration.matrix = alignment.rotation * r.mag.calibration.matrix;
  r.mag_alignment_deg = alignment.rotation_deg;
  r.dip_deg = alignment.dip_deg;
  r.dip_std_deg = alignment.dip_std_deg;
  return r;
}

}  // namespace flexnav
