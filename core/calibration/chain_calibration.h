#pragma once
// Every sensor of a chain from one calibration recording (the chain turned through many
// orientations with still holds): accelerometer (full model, still samples, local g),
// gyroscope bias (still periods), magnetometer (full model, normalised: the fitted field
// magnitude is reported), with both calibrated the field's dip angle, and the gyroscope's
// matrix from the turns between holds.
#include <map>
#include <vector>

#include "core/calibration/gyro_alignment.h"
#include "core/calibration/gyro_bias.h"
#include "core/calibration/mag_alignment.h"
#include "core/calibration/sensor_calibration.h"
#include "core/calibration/triad_calibration.h"
#include "core/common/samples.h"

namespace flexnav {

/// The still samples' calibrated accelerometer and magnetometer readings, paired by instant (only
/// at rest does the accelerometer point up): what the dip and the alignment are fitted to.
struct StillFieldPairs {
  std::vector<Eigen::Vector3d> accel, mag;
};
StillFieldPairs stillFieldPairs(const std::vector<Eigen::Vector3d>& raw_accel, const EllipsoidCalibration& accel,
                                const std::vector<Eigen::Vector3d>& raw_mag, const EllipsoidCalibration& mag,
                                int still_window);

struct SensorCalibrationReport {
  int sensor = 0;
  TriadCalibrationReport accel;
  GyroBiasEstimate gyro;
  TriadCalibrationReport mag;
  double field_uT = 0.0;      // the magnetometer's fitted reference norm
  double dip_deg = 0.0;       // mean over still samples, + = field below the horizon
  double dip_std_deg = 0.0;
  double mag_alignment_deg = 0.0;  // the magnetometer's rotation into the accelerometer's axes (core/calibration/mag_alignment.h)
  GyroAlignment gyro_alignment;    // core/calibration/gyro_alignment.h
};

/// Throws std::invalid_argument "sensor N: reason" for the first sensor whose data cannot be
/// calibrated.
SensorCalibrationReport calibrateSensor(const std::vector<ImuSample>& samples, double gravity_mps2,
                                        int still_window);

/// Every sensor of a chain recording calibrated (calibrateSensor), as `calibrate --chain` reports it.
std::vector<SensorCalibrationReport> calibrateChainReports(const std::map<int, std::vector<ImuSample>>& samples,
                                                          double gravity_mps2, int still_window);

/// Every sensor of a chain recording calibrated (calibrateSensor) into what the pipeline applies.
std::map<int, SensorCalibration> calibrateChain(const std::map<int, std::vector<ImuSample>>& samples,
                                                double gravity_mps2, int still_window);

}  // namespace flexnav
