#pragma once
// One sensor's calibration as the pipeline applies it: accelerometer and magnetometer
// ellipsoid models (calibrated = matrix * (raw - offset)) and the gyroscope's bias and matrix
// (calibrated = matrix * (raw - bias): core/calibration/gyro_alignment.h).
#include <map>
#include <vector>

#include "core/calibration/ellipsoid_model.h"
#include "core/common/samples.h"

namespace flexnav {

struct SensorCalibration {
  EllipsoidCalibration accel;  // raw m/s^2 -> m/s^2
  EllipsoidCalibration mag;    // raw uT -> uT
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d gyro_matrix = Eigen::Matrix3d::Identity();

  ImuSample apply(ImuSample raw) const {
    raw.accel_mps2 = accel.apply(raw.accel_mps2);
    raw.mag_uT = mag.apply(raw.mag_uT);
    raw.gyro_radps = gyro_matrix * (raw.gyro_radps - gyro_bias_radps);
    return raw;
  }
};

/// Whether applying it changes a sample: false for none at all, or identities only (a file that
/// leaves the sensors as they came, biases and scales in).
bool changesSamples(const std::map<int, SensorCalibration>& calibration);

/// Every sample of every sensor calibrated; throws std::invalid_argument naming a sensor that
/// has samples but no calibration.
std::map<int, std::vector<ImuSample>> applyCalibration(const std::map<int, SensorCalibration>& calibration,
                                                       std::map<int, std::vector<ImuSample>> samples);

}  // namespace flexnav
