#pragma once
// The cradle reference (paper section 4): while the instrument rests straight in its cradle,
// every sensor's true orientation is known (base orientation * sensor_to_segment). The
// difference to what its AHRS says is split into a world-side part (the AHRS's frame, east-
// north-up, into the frame the base is given in: a tilt that takes up to that frame's up, then a
// heading offset about up, the magnetometer's north against the true one) and the rest on the
// sensor side (the mounting as it really is), and both are removed from then on.
#include <vector>

#include <Eigen/Geometry>

namespace flexnav {

struct OrientationCorrection {
  Eigen::Quaterniond world_side = Eigen::Quaterniond::Identity();   // tilt (fixed by up) * heading
  Eigen::Quaterniond sensor_side = Eigen::Quaterniond::Identity();

  Eigen::Quaterniond apply(const Eigen::Quaterniond& sensor_to_world) const {
    return (world_side * sensor_to_world * sensor_side).normalized();
  }
  double headingOffset_rad() const;  // about up, after the tilt is taken out
  Eigen::Quaterniond tilt = Eigen::Quaterniond::Identity();  // up (0, 0, 1) onto the base frame's up
};

/// The correction for which apply(measured) == expected exactly. `up` is the base frame's up
/// (a unit vector in it): (0, 0, 1) when the base is given in a frame with z up, as the
/// simulator's world and a fixed base are; an optical tracker's frame has its own.
OrientationCorrection cradleCorrection(const Eigen::Quaterniond& measured_sensor_to_world,
                                       const Eigen::Quaterniond& expected_sensor_to_world,
                                       const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// The base frame's up as the cradle shows it: the AHRS's up (0, 0, 1) carried through each
/// sensor's known orientation there, averaged over the sensors (their tilt comes from gravity,
/// which every accelerometer sees the same). Each sensor's up is off by its accelerometer's axes'
/// own rotation (about half a degree), which the sensor-side correction takes out and which turns
/// with the sensor; their mean (0.1 to 0.2 deg over 32 sensors) put on the world side turns the
/// whole shaft wrongly once it has turned (a twisted insertion: 1.85 -> 2.40 mm rms). So a frame
/// whose z is up within 3 standard errors of that mean (the AHRS's own, the simulator's, a fixed
/// base's, a levelled tracker's) keeps z.
Eigen::Vector3d cradleUp(const std::vector<Eigen::Quaterniond>& measured_sensor_to_world,
                         const std::vector<Eigen::Quaterniond>& expected_sensor_to_world);

}  // namespace flexnav
