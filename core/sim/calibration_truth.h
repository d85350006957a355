#pragma once
// How well a sensor's calibration undoes the errors the simulator drew for it: the worst error
// of the calibrated reading's magnitude over every direction (what tilt and heading rest on),
// next to the uncalibrated one, and the gyroscope's bias left over.
#include <vector>

#include "core/calibration/chain_calibration.h"
#include "core/sim/chain_simulator.h"

namespace flexnav {

struct SensorCalibrationError {
  int sensor = 0;
  double accel_norm_rel = 0.0;      // max over directions of | |calibrated g| - g | / g
  double raw_accel_norm_rel = 0.0;  // the same without calibration
  double mag_norm_rel = 0.0;        // of the field, against the calibrated field's mean magnitude
  double raw_mag_norm_rel = 0.0;
  double gyro_bias_dps = 0.0;       // |fitted bias - true initial bias|
  double raw_gyro_bias_dps = 0.0;   // |true initial bias|
};

/// `truth` is the sensor's as the simulator drew it; `gravity_mps2` and `field_uT` the true
/// magnitudes.
SensorCalibrationError calibrationErrorAgainstTruth(const SensorCalibrationReport& fitted, const SensorErrorTruth& truth,
                                                    double gravity_mps2, double field_uT);

/// Every fitted sensor against its truth (matched by sensor id); throws std::invalid_argument
/// for a fitted sensor without one.
std::vector<SensorCalibrationError> calibrationErrorsAgainstTruth(const std::vector<SensorCalibrationReport>& fitted,
                                                                  const std::vector<SensorErrorTruth>& truth,
                                                                  double gravity_mps2, double field_uT);

struct ErrorSpread {
  double max = 0.0, rms = 0.0;  // over the sensors
};

/// A chain's calibration errors over its sensors: the magnitudes' in per cent, the gyroscopes'
/// bias in deg/s, each calibrated and uncalibrated.
struct ChainCalibrationErrors {
  ErrorSpread accel_pct, raw_accel_pct, mag_pct, raw_mag_pct, gyro_bias_dps, raw_gyro_bias_dps;
};

/// All zero for no sensors.
ChainCalibrationErrors spreadOverSensors(const std::vector<SensorCalibrationError>& errors);

}  // namespace flexnav
