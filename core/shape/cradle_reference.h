#pragma once
// The cradle reference (paper section 4): while the instrument rests straight in its cradle,
// every sensor's true orientation is known (base orientation * sensor_to_segment). The
// difference to what its AHRS says is split into a heading offset on the world side (about up:
// the magnetometer's north against the true one) and the rest on the sensor side (the mounting
// as it really is), and both are removed from then on.
#include <Eigen/Geometry>

namespace flexnav {

struct OrientationCorrection {
  Eigen::Quaterniond world_side = Eigen::Quaterniond::Identity();   // about the up axis only
  Eigen::Quaterniond sensor_side = Eigen::Quaterniond::Identity();

  Eigen::Quaterniond apply(const Eigen::Quaterniond& sensor_to_world) const {
    return (world_side * sensor_to_world * sensor_side).normalized();
  }
  double headingOffset_rad() const;
};

/// The correction for which apply(measured) == expected exactly.
OrientationCorrection cradleCorrection(const Eigen::Quaterniond& measured_sensor_to_world,
                                       const Eigen::Quaterniond& expected_sensor_to_world);

}  // namespace flexnav
