#pragma once
// Calibration of one 3-axis sensor (accelerometer or magnetometer) from samples taken in many
// orientations: drop non-finite and saturated samples, keep the quasi-static ones
// (accelerometers), seed with the algebraic fit, refine with Levenberg-Marquardt on the norm
// error (Ceres, Huber loss), then judge the result the way ArduPilot's and NXP's compass
// calibrations do: refuse what the data cannot determine, warn about what is implausible.
#include <string>
#include <vector>

#include "core/calibration/ellipsoid_model.h"

namespace flexnav {

enum class SensorKind { kAccelerometer, kMagnetometer, kGeneric };

struct TriadCalibrationSettings {
  EllipsoidModel model = EllipsoidModel::kFull;
  SensorKind kind = SensorKind::kGeneric;
  double reference_norm = 0.0;  // > 0: the known magnitude (local g, 1 for data in g, field);
                                // 0: normalised, the fitted ellipsoid's mean radius
  double full_scale = 0.0;      // > 0: |axis| >= 0.999 of this is saturated; 0: detect clipping
  bool static_only = true;      // fit the quasi-static samples only (accelerometers)
  int still_window = 25;        // samples
};

struct TriadCalibrationReport {
  EllipsoidCalibration calibration;
  int samples_total = 0;
  int samples_used = 0;
  int saturated_dropped = 0;
  int moving_dropped = 0;
  double rms_norm_error_rel = 0.0;      // relative norm spread after, over the samples used
  double rms_norm_error_rel_raw = 0.0;  // the same samples before calibration
  double rms_norm_error_rel_all = 0.0;  // after, over every valid sample
  double algebraic_rms_norm_error_rel = 0.0;  // the seed's spread over the samples used
  bool converged = false;
  int iterations = 0;
  std::vector<std::string> warnings;
};

/// Throws std::invalid_argument with an instruction for the user when the data cannot
/// determine the model: empty, NaN, all saturated, too few samples, one orientation, one
/// plane, a small cap of the sphere.
TriadCalibrationReport calibrateTriad(const std::vector<Eigen::Vector3d>& raw,
                                      const TriadCalibrationSettings& settings);

/// The magnitude accelerometer data is in, recognised by its mean norm: 1 (g) or standard
/// gravity (m/s^2), within 20 %; 0 (normalise) for anything else and for other sensors.
double referenceNormOfUnits(SensorKind kind, const std::vector<Eigen::Vector3d>& raw);

/// Indices of samples whose axes sit at a clipping level (full_scale > 0: that level; else the
/// per-axis extreme when at least 1 % of the samples, and 5, share it).
std::vector<bool> detectSaturated(const std::vector<Eigen::Vector3d>& raw, double full_scale);

}  // namespace flexnav
