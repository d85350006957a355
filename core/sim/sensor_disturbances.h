#pragma once
// What a scope's sensor meets besides the Earth's fields, added to a simulated recording
// (sensor_rotation.h): a magnet fixed to the sensor, a magnet it passes, vibration.
#include <Eigen/Core>

#include "core/sim/sensor_rotation.h"

namespace flexnav {

/// A magnet fixed to the sensor from `from_s` on: a constant offset in the sensor frame (a hard
/// iron offset the calibration did not see).
void addAttachedMagnet(SensorRecording& r, double from_s, const Eigen::Vector3d& offset_uT);

/// A magnet fixed in the world that the sensor passes: the sensor moves at `speed_mps` along
/// `path_world` (unit), closest to the magnet at `closest_s`, `distance_m` from it along
/// `towards_magnet_world` (unit, at right angles to the path); the magnet's moment (A m^2, world
/// frame) gives a dipole field.
struct PassedMagnet {
  Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d path_world = Eigen::Vector3d::UnitX();
  Eigen::Vector3d towards_magnet_world = Eigen::Vector3d::UnitY();
  double distance_m = 0.1, speed_mps = 0.02, closest_s = 0.0;
};
void addPassedMagnet(SensorRecording& r, const PassedMagnet& magnet);

/// A dipole's field (uT) at `offset_m` from it.
Eigen::Vector3d dipoleField_uT(const Eigen::Vector3d& moment_Am2, const Eigen::Vector3d& offset_m);

/// Vibration from `from_s` to `to_s`: a sinusoidal acceleration of `accel_mps2` amplitude at
/// `frequency_hz` along `axis_sensor` (unit), and the shaking rate it comes with, `rate_radps`
/// about an axis at right angles to it.
struct Vibration {
  double from_s = 0.0, to_s = 0.0, frequency_hz = 0.0, accel_mps2 = 0.0, rate_radps = 0.0;
  Eigen::Vector3d axis_sensor = Eigen::Vector3d::UnitZ();
};
void addVibration(SensorRecording& r, const Vibration& vibration);

}  // namespace flexnav
