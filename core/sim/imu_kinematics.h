#pragma once
// Ideal (error-free) IMU readings of sensors on a moving instrument, from its poses:
// angular rate and acceleration by central differences in time, then
//   gyro = body angular rate, accel = R^T (a - g), mag = R^T m   (R: sensor to world).
#include <vector>

#include "core/common/instrument.h"
#include "core/sim/earth_model.h"
#include "core/sim/instrument_motion.h"

namespace flexnav {

struct IdealReading {
  Pose sensor_to_world;
  Eigen::Vector3d gyro_radps;
  Eigen::Vector3d accel_mps2;
  Eigen::Vector3d mag_uT;
};

/// Readings of every sensor of `instrument` at time t. `step_s` is the difference step.
std::vector<IdealReading> idealReadings(const InstrumentMotion& motion,
                                        const InstrumentConfig& instrument,
                                        const EarthModel& earth, double t_s,
                                        double step_s = 1e-3);

}  // namespace flexnav
