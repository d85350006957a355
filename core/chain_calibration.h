#pragma once
// Every sensor of a chain from one calibration recording (the chain turned through many
// orientations with still holds): accelerometer (full model, still samples, local g),
// gyroscope bias (still periods), magnetometer (full model, normalised: the fitted field
// magnitude is reported) and, with both calibrated, the field's dip angle.
#include <map>
#include <vector>

#include "core/gyro_bias.h"
#include "core/mag_alignment.h"
#include "core/samples.h"
#include "core/sensor_calibration.h"
#include "core/triad_calibration.h"

namespace flexnav {

struct SensorCalibrationReport {
  int sensor = 0;
  TriadCalibrationReport accel;
  GyroBiasEstimate gyro;
  TriadCalibrationReport mag;
  double field_uT = 0.0;      // the magnetometer's fitted reference norm
  double dip_deg = 0.0;       // mean over still samples, + = field below the horizon
  double dip_std_deg = 0.0;
  double mag_alignment_deg = 0.0;  // the magnetometer's rotation into the accelerometer's axes (core/mag_alignment.h)
};

/// Throws std::invalid_argument "sensor N: reason" for the first sensor whose data cannot be
/// calibrated.
SensorCalibrationReport calibrateSensor(const std::vector<ImuSample>& samples, double gravity_mps2,
                                        int still_window);

/// Every sensor of a chain recording calibrated (calibrateSensor) into what the pipeline applies.
std::map<int, SensorCalibration> calibrateChain(const std::map<int, std::vector<ImuSample>>& samples,
                                                double gravity_mps2, int still_window);

}  // namespace flexnav
